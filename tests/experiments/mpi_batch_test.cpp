// Sharded `batch` (experiments/batch_runner.hpp) under `mpirun -np 2`: the same summary as one
// process, a rank killed with kill -9 mid-run, and --resume with another rank count. Each test
// skips when mpirun or the MPI build is missing. Small configs: two or four short random routes.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

#include "tests/experiments/mpi_run.hpp"

namespace {
using namespace sd_test;
using nlohmann::json;

// `routes` routes of 150-300 m in town01 with light traffic: ~1 s of driving each.
fs::path TinyConfig(const fs::path& dir, int routes) {
  return Write(dir / "tiny.yaml",
               "scenario:\n  network: " + std::string(SD_SOURCE_DIR) +
                   "/networks/town01/town01.net.xml\n  random_routes: {count: " + std::to_string(routes) +
                   ", min_length: 150, max_length: 300, seed: 3}\n"
                   "traffic:\n  vehicles: 5\n  pedestrians: 5\nseeds: [0]\n");
}

// The summary without what differs between two runs of the same episodes: wall time and the
// run's start.
json Untimed(json s) {
  s.erase("run");
  for (json& e : s["episodes"]) e.erase("wall_seconds");
  return s;
}

// (route, seed) of every episode, and whether each appears once.
std::pair<std::set<std::pair<std::string, int>>, bool> Keys(const json& summary) {
  std::set<std::pair<std::string, int>> keys;
  bool once = true;
  for (const json& e : summary["episodes"])
    once = keys.insert({e["route"].get<std::string>(), e["seed"].get<int>()}).second && once;
  return {keys, once};
}

TEST(MpiBatch, ShardedSummaryEqualsTheSingleProcessOne) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_batch_equal");
  const std::string cfg = TinyConfig(d, 2).string();
  const RunResult one = Sumodrive("batch --quiet --config " + cfg + " --out " + (d / "one").string());
  ASSERT_EQ(one.status, 0) << one.output;
  const RunResult two = Mpirun(2, "batch --quiet --config " + cfg + " --out " + (d / "two").string());
  ASSERT_EQ(two.status, 0) << two.output;
  // The episodes were dealt: one to each rank.
  EXPECT_NE(two.output.find("2 episodes over 2 ranks (rank 0: 1, rank 1: 1)"), std::string::npos) << two.output;
  const json a = ReadJsonFile(d / "one" / "summary.json"), b = ReadJsonFile(d / "two" / "summary.json");
  ASSERT_EQ(b["episodes"].size(), 2u);
  EXPECT_EQ(Untimed(a), Untimed(b));
}

// kill -9 of rank 1 once an episode is recorded: mpirun ends the job with a non-zero status,
// the summary on disk is valid JSON holding only whole episodes, and --resume in one process
// runs the rest: every route x seed exactly once, as in episodes.jsonl.
TEST(MpiBatch, KilledRankEndsTheJobAndResumeWithOneRankCompletesEachEpisodeOnce) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_batch_kill");
  const std::string cfg = TinyConfig(d, 4).string(), out = (d / "out").string();
  const std::string log = out + "/episodes.jsonl";
  const RunResult killed = Shell(
      "(" + MpirunLine(2, "batch --quiet --config " + cfg + " --out " + out) + " & m=$!; n=0; while [ \"$(cat " + log +
      " 2>/dev/null | wc -l)\" -lt 2 ] && [ $n -lt 600 ]; do sleep 0.05; "
      "n=$((n+1)); done; for p in $(pgrep -P $m); do tr '\\0' '\\n' < /proc/$p/environ | grep -qx "
      "OMPI_COMM_WORLD_RANK=1 && kill -9 $p && echo killed=$p; done; wait $m; echo status=$?)");
  ASSERT_NE(killed.output.find("killed="), std::string::npos) << killed.output;
  EXPECT_EQ(killed.output.find("status=0"), std::string::npos) << killed.output;
  const json partial = ReadJsonFile(d / "out" / "summary.json");  // throws (fails) on a torn file
  EXPECT_LT(partial["episodes"].size(), 4u);
  EXPECT_TRUE(Keys(partial).second);

  const RunResult resumed = Sumodrive("batch --quiet --resume --config " + cfg + " --out " + out);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  const json full = ReadJsonFile(d / "out" / "summary.json");
  const auto [keys, once] = Keys(full);
  EXPECT_EQ(full["episodes"].size(), 4u);
  EXPECT_EQ(keys.size(), 4u);
  EXPECT_TRUE(once);
  EXPECT_EQ(Shell("wc -l < " + log).output, "5\n");  // the header and each episode once
}

// A folder a single process started, resumed by two ranks: the ranks run only what is left.
TEST(MpiBatch, TwoRanksResumeAOneProcessRun) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_batch_resume");
  const std::string cfg = TinyConfig(d, 2).string(), out = (d / "out").string();
  ASSERT_EQ(Sumodrive("batch --quiet --seeds 0 --config " + cfg + " --out " + out).status, 0);
  const RunResult two = Mpirun(2, "batch --quiet --resume --seeds 0,1 --config " + cfg + " --out " + out);
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_NE(two.output.find("2 episodes over 2 ranks"), std::string::npos) << two.output;
  const json full = ReadJsonFile(d / "out" / "summary.json");
  EXPECT_EQ(full["episodes"].size(), 4u);
  EXPECT_TRUE(Keys(full).second);
}

// Bad input under mpirun exits 2 with the message, not a hang.
TEST(MpiBatch, BadInputOnEveryRankExits2) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_batch_bad");
  const RunResult r =
      Mpirun(2, "batch --quiet --seeds 0,x --config " + TinyConfig(d, 2).string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--seeds"), std::string::npos) << r.output;
}

}  // namespace
