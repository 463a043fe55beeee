// `study` under `mpirun -np 2` (experiments/mpi_study.hpp): the cells dealt to the ranks give
// the study.json of one process (timing fields aside), --resume works across rank counts, and
// a rank killed with kill -9 mid-cell ends the job with what was lost recorded, after which one
// process finishes every cell exactly once. Small studies: 2-3 cells of one short town01 route.
// Each test skips when mpirun or the MPI build is missing.
#include <gtest/gtest.h>

#include <string>

#include "tests/experiments/mpi_run.hpp"

namespace {
using namespace sd_test;
using nlohmann::json;

// One cell per entry of `vehicles` (traffic.vehicles, e.g. "2, 4, 6") of the autopilot on one
// town01 route of `route_m` (min, max length; 150-300 m: ~1 s of driving an episode), one
// episode per entry of `seeds`.
fs::path TinyStudy(const fs::path& dir, const std::string& vehicles = "2, 4, 6",
                   const std::string& route_m = "min_length: 150, max_length: 300", const std::string& seeds = "0") {
  Write(dir / "tiny.yaml", "scenario:\n  network: " + std::string(SD_SOURCE_DIR) +
                               "/networks/town01/town01.net.xml\n  random_routes: {count: 1, " + route_m +
                               ", seed: 3}\ntraffic:\n  vehicles: 5\n  pedestrians: 5\nseeds: [0]\n");
  return Write(dir / "study.yaml", "name: mpi_tiny\nbase: tiny.yaml\naxes:\n  traffic.vehicles: [" + vehicles +
                                       "]\nagents:\n  - autopilot\n"
                                       "seeds: [" +
                                       seeds + "]\n");
}

// study.json without what differs between two runs of the same cells.
json Untimed(json s) {
  s.erase("run");
  for (json& c : s["cells"]) c.erase("wall_seconds");
  return s;
}

std::string StudyArgs(const fs::path& study, const fs::path& out, const std::string& extra = "") {
  return "study --jobs 1 --config " + study.string() + " --out " + out.string() + (extra.empty() ? "" : " " + extra);
}

// The number of lines of a cell's episodes.jsonl (the header and one line per episode run).
std::size_t EpisodeLines(const fs::path& out, const json& cell) {
  const RunResult r =
      Shell("wc -l < " + (out / "cells" / cell["name"].get<std::string>() / "batch" / "episodes.jsonl").string());
  return r.status == 0 ? std::stoul(r.output) : 0;
}

TEST(MpiStudy, TwoRanksWriteTheStudyOfOneProcessAndResumeAcrossRankCounts) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_study_equal");
  const fs::path study = TinyStudy(d, "2, 4");
  const RunResult one = Sumodrive(StudyArgs(study, d / "one"));
  ASSERT_EQ(one.status, 0) << one.output;
  const RunResult two = Mpirun(2, StudyArgs(study, d / "two"));
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_NE(two.output.find("2 cells to run over 2 ranks (rank 0: 1, rank 1: 1)"), std::string::npos) << two.output;
  const json a = ReadJsonFile(d / "one" / "study.json");
  ASSERT_EQ(a["cells"].size(), 2u);
  EXPECT_EQ(Untimed(a), Untimed(ReadJsonFile(d / "two" / "study.json")));
  // A folder one process started with one cell, finished by two ranks: only the other runs.
  const std::string first = a["cells"][0]["name"];
  ASSERT_EQ(Sumodrive(StudyArgs(study, d / "resumed", "--only " + first)).status, 0);
  const RunResult rest = Mpirun(2, StudyArgs(study, d / "resumed", "--resume"));
  ASSERT_EQ(rest.status, 0) << rest.output;
  EXPECT_NE(rest.output.find("1 cells to run over 2 ranks (rank 0: 1, rank 1: 0)"), std::string::npos) << rest.output;
  const json resumed = ReadJsonFile(d / "resumed" / "study.json");
  EXPECT_EQ(Untimed(a), Untimed(resumed));
  for (const json& c : resumed["cells"]) EXPECT_EQ(EpisodeLines(d / "resumed", c), 2u) << c.dump();
}

// kill -9 of rank 1 while both ranks run a cell: Open MPI sends SIGTERM to rank 0 about 1 s
// later (and SIGKILL 1 s after that), which stops its own cell and records every running cell
// as interrupted at once; the job ends within seconds, non-zero, with a valid study.json, and
// one process resumes it: every cell done, each run once (its episodes.jsonl holds its one
// episode once).
TEST(MpiStudy, KilledRankEndsTheJobAndOneProcessResumeRunsEachCellOnce) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_study_kill");
  const fs::path study = TinyStudy(d), out = d / "out";
  const std::string mpirun = MpirunLine(2, StudyArgs(study, out));
  const RunResult killed =
      Shell("(timeout 120 " + mpirun + " & m=$!; n=0; while [ \"$(ls " + (out / "cells").string() +
            " 2>/dev/null | wc -l)\" -lt 2 ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n+1)); done; sleep 0.5; "
            "for p in $(pgrep -P $(pgrep -P $m -x mpirun)); do tr '\\0' '\\n' < /proc/$p/environ | grep -qx "
            "OMPI_COMM_WORLD_RANK=1 && kill -9 $p && echo killed=$p; done; t=$(date +%s); wait $m; "
            "echo status=$? after=$(( $(date +%s) - t ))s)");
  ASSERT_NE(killed.output.find("killed="), std::string::npos) << killed.output;
  EXPECT_EQ(killed.output.find("status=0 "), std::string::npos) << killed.output;
  EXPECT_EQ(killed.output.find("status=124 "), std::string::npos) << killed.output;  // not the 120 s timeout
  const std::size_t after = killed.output.find("after=");
  ASSERT_NE(after, std::string::npos) << killed.output;
  EXPECT_LT(std::stoi(killed.output.substr(after + 6)), 20) << killed.output;  // no hang
  EXPECT_NE(killed.output.find("recorded interrupted, running on other ranks"), std::string::npos) << killed.output;
  const json partial = ReadJsonFile(out / "study.json");  // throws (fails) on a torn file
  int done = 0;
  for (const json& c : partial["cells"]) {
    EXPECT_NE(c["status"], "running") << c.dump();
    done += c["status"] == "done";
  }
  EXPECT_LT(done, 3);

  const RunResult resumed = Sumodrive(StudyArgs(study, out, "--resume"));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  const json full = ReadJsonFile(out / "study.json");
  for (const json& c : full["cells"]) {
    EXPECT_EQ(c["status"], "done") << c.dump();
    EXPECT_EQ(EpisodeLines(out, c), 2u) << c.dump();
  }
}

// While a 2-rank study runs, rank 0 holds OUT's lock (a second study there exits 2); SIGINT to
// mpirun (Ctrl-C) reaches every rank as SIGTERM: each stops its running cell, rank 1 reports
// its cell to rank 0, and study.json records both cells interrupted with the batch's exit 143.
TEST(MpiStudy, TheLockHoldsAndSigintToMpirunStopsTheCellsOfEveryRank) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_study_sigint");
  // Ten 800-1500 m episodes a cell: the cells must outlast the second study's start and lock
  // check (one short episode did not, on a quiet machine).
  const fs::path study = TinyStudy(d, "2, 4, 6", "min_length: 800, max_length: 1500", "0, 1, 2, 3, 4, 5, 6, 7, 8, 9");
  const fs::path out = d / "out";
  const RunResult r =
      Shell("(" + MpirunLine(2, StudyArgs(study, out)) + " & m=$!; n=0; while [ \"$(ls " + (out / "cells").string() +
            " 2>/dev/null | wc -l)\" -lt 2 ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n+1)); done; " +
            std::string(SD_BINARY_DIR) + "/sumodrive " + StudyArgs(study, out, "--resume") +
            "; echo lock=$?; t=$(date +%s); kill -INT $m; wait $m; echo after=$(( $(date +%s) - t ))s)");
  EXPECT_NE(r.output.find("another `sumodrive study` is running in this folder"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lock=2"), std::string::npos) << r.output;
  const std::size_t after = r.output.find("after=");
  ASSERT_NE(after, std::string::npos) << r.output;
  EXPECT_LT(std::stoi(r.output.substr(after + 6)), 20) << r.output;
  const json s = ReadJsonFile(out / "study.json");
  int interrupted = 0;
  for (const json& c : s["cells"]) {
    EXPECT_NE(c["status"], "running") << c.dump();
    EXPECT_NE(c["status"], "done") << c.dump();  // stopped within the first cells' driving
    if (c["status"] == "interrupted") {
      ++interrupted;
      EXPECT_EQ(c["exit"], 143) << c.dump();  // its batch ran to the signal and stopped cleanly
    }
  }
  EXPECT_EQ(interrupted, 2) << s.dump();
}

// A rank that does not see rank 0's --out (another folder here, as on a node without the
// shared file system) is refused with exit 2 before any cell runs.
TEST(MpiStudy, RanksThatDoNotShareTheFolderAreRefused) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_study_unshared");
  const fs::path study = TinyStudy(d);
  // Rank 1 is started in another working folder, so the relative --out is another folder.
  fs::create_directories(d / "a");
  fs::create_directories(d / "b");
  const std::string exe = std::string(SD_BINARY_DIR) + "/sumodrive " + StudyArgs(study, "out");
  const RunResult r = Shell("mpirun --allow-run-as-root --oversubscribe -np 1 -wdir " + (d / "a").string() + " " + exe +
                            " : -np 1 -wdir " + (d / "b").string() + " " + exe);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("does not see rank 0's study folder"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "a" / "out" / "study.json"));
}

}  // namespace
