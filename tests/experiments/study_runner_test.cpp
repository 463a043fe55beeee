// `sumodrive study` end to end on the real stack: the smoke study (2 x 2 cells of town01 with
// the autopilot), and a study of the same cells on shorter routes killed with kill -9 mid-cell
// that --resume finishes with the same study.json as an uninterrupted run, no cell lost or run
// twice.
#include "experiments/study_runner.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_run.hpp"
#include "study_test_dir.hpp"

namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

json ReadJson(const fs::path& f) {
  std::ifstream in(f);
  return json::parse(in, nullptr, false);
}

// study.json without its timing fields.
json WithoutTiming(json s) {
  s.erase("run");
  for (json& c : s["cells"]) c.erase("wall_seconds");
  return s;
}

std::string StudyCommand(const fs::path& out, const std::string& extra,
                         const std::string& study = sd_test::SmokeStudy()) {
  return "study --config " + study + " --out " + out.string() + " " + extra;
}

// The smoke study's 2 x 2 cells, each on two town01 routes of 150-300 m (random, fixed seed;
// ~46 s of driving an episode, against 135-184 s on the smoke study's routes) with 5 vehicles
// and 5 pedestrians: for the tests of interrupting and resuming, which need cells, not driving.
std::string ShortStudy(const fs::path& dir) {
  std::ofstream(dir / "short_base.yaml")
      << "scenario:\n  network: town01\n  random_routes: {count: 2, min_length: 150, max_length: 300, seed: 3}\n"
      << "traffic: {vehicles: 5, pedestrians: 5, signal_mode: scaled}\nseeds: [0]\n";
  std::ofstream(dir / "short_study.yaml")
      << "name: traffic_lights_short\nbase: short_base.yaml\n"
      << "axes:\n  traffic.cycle_scale: [1.0, 0.5]\n  traffic.yellow_scale: [1.0, 0.5]\n"
      << "agents:\n  - autopilot\nseeds: [0]\n";
  return (dir / "short_study.yaml").string();
}

class StudyRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = sd_test::StudyTempDir("runner"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(StudyRunnerTest, SmokeStudyRunsEveryCellAndWritesTablesAndPlots) {
  const fs::path out = dir_ / "smoke";
  const sd_test::RunResult r = sd_test::Sumodrive(StudyCommand(out, "--jobs 2"));
  ASSERT_EQ(r.status, 0) << r.output;
  const json s = ReadJson(out / "study.json");
  ASSERT_EQ(s["cells"].size(), 4u);
  for (const json& c : s["cells"]) {
    EXPECT_EQ(c["status"], "done") << c.dump();
    EXPECT_GE(c["metrics"]["driving_score"].get<double>(), 0.5) << c.dump();
    EXPECT_EQ(c["metrics"]["episodes"].get<int>(), 2) << c.dump();
    const fs::path cell = out / "cells" / c["name"].get<std::string>();
    const json summary = ReadJson(cell / "batch" / "summary.json");
    EXPECT_DOUBLE_EQ(summary["aggregate"]["driving_score"]["mean"].get<double>(),
                     c["metrics"]["driving_score"].get<double>());
    EXPECT_TRUE(fs::exists(cell / "config.yaml"));
  }
  EXPECT_TRUE(fs::exists(out / "cells" / "autopilot__cycle_scale=0.5__yellow_scale=1.0" / "batch" / "summary.json"));
  std::ifstream md(out / "study.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("## autopilot"), std::string::npos) << text;
  EXPECT_NE(text.find("| 0.5 | 1.0 |"), std::string::npos) << text;
  EXPECT_GT(fs::file_size(out / "heatmap_autopilot.png"), 1000u);
  EXPECT_GT(fs::file_size(out / "plot_route_completion_vs_yellow_scale.png"), 1000u);
  EXPECT_NE(r.output.find("[4/4]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ETA"), std::string::npos) << r.output;
  // Resuming a finished study runs nothing.
  const sd_test::RunResult again = sd_test::Sumodrive(StudyCommand(out, "--resume"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("4 cells, 0 to run"), std::string::npos) << again.output;
}

// Starts `study` with `jobs` cells at a time in the background (stderr to `log`).
pid_t StartStudy(const std::string& study, const fs::path& out, const char* jobs, const fs::path& log) {
  const std::string bin = std::string(SD_BINARY_DIR) + "/sumodrive";
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen(log.c_str(), "w", stderr)) _exit(126);
    execl(bin.c_str(), bin.c_str(), "study", "--config", study.c_str(), "--out", out.c_str(), "--jobs", jobs, nullptr);
    _exit(127);
  }
  return pid;
}

// Polls OUT/study.json until at least `done` cells are done and one is running (with its
// batch started); false after 120 s.
bool WaitForRunningCell(const fs::path& out, int done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const json s = ReadJson(out / "study.json");
    if (!s.is_object() || s["progress"]["done"].get<int>() < done) continue;
    for (const json& c : s["cells"])
      if (c["status"] == "running" && fs::exists(out / "cells" / c["name"].get<std::string>() / "batch.log"))
        return true;
  }
  return false;
}

// Starts `study` (one cell at a time) and kills it with SIGKILL once a cell is done and the
// next one has run a while; the pid is reaped.
void RunAndKillMidCell(const std::string& study, const fs::path& out) {
  const pid_t pid = StartStudy(study, out, "1", out.parent_path() / "killed.log");
  ASSERT_GT(pid, 0);
  const bool mid_cell = WaitForRunningCell(out, 1);
  if (mid_cell) std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(mid_cell) << "the study never reached a second cell";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study ended before it was killed";
}

TEST_F(StudyRunnerTest, KillNineMidCellThenResumeEqualsAnUninterruptedRun) {
  const fs::path ref = dir_ / "ref", out = dir_ / "killed";
  const std::string study = ShortStudy(dir_);
  const sd_test::RunResult full = sd_test::Sumodrive(StudyCommand(ref, "--jobs 2", study));
  ASSERT_EQ(full.status, 0) << full.output;
  RunAndKillMidCell(study, out);
  // The cells finished before the kill, with their exit.json as written then.
  std::map<std::string, std::string> finished;
  const json killed = ReadJson(out / "study.json");
  for (const json& c : killed["cells"]) {
    if (c["status"] != "done") continue;
    std::ifstream in(out / "cells" / c["name"].get<std::string>() / "exit.json");
    finished[c["name"]] = std::string((std::istreambuf_iterator<char>(in)), {});
  }
  ASSERT_GE(finished.size(), 1u);
  ASSERT_LT(finished.size(), 4u);
  const sd_test::RunResult resumed = sd_test::Sumodrive(StudyCommand(out, "--resume --jobs 2", study));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  const std::string to_run = std::to_string(4 - finished.size()) + " to run";
  EXPECT_NE(resumed.output.find(to_run), std::string::npos) << resumed.output;
  for (const auto& [name, exit_json] : finished) {  // not run twice
    std::ifstream in(out / "cells" / name / "exit.json");
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), exit_json) << name;
    EXPECT_EQ(resumed.output.find(name), std::string::npos) << name << " ran again:\n" << resumed.output;
  }
  const json a = WithoutTiming(ReadJson(ref / "study.json")), b = WithoutTiming(ReadJson(out / "study.json"));
  EXPECT_EQ(a, b) << "uninterrupted:\n" << a.dump(1) << "\nresumed:\n" << b.dump(1);
  for (const json& c : b["cells"]) {  // none lost, each episode once
    EXPECT_EQ(c["status"], "done") << c.dump();
    EXPECT_EQ(ReadJson(out / "cells" / c["name"].get<std::string>() / "batch" / "summary.json")["episodes"].size(), 2u);
  }
}

}  // namespace

namespace {

TEST_F(StudyRunnerTest, SigtermStopsTheRunningCellsWritesStudyJsonAndExits143) {
  const fs::path out = dir_ / "term", log = dir_ / "term.log";
  const std::string study = ShortStudy(dir_);
  const pid_t pid = StartStudy(study, out, "2", log);
  ASSERT_GT(pid, 0);
  const bool running = WaitForRunningCell(out, 0);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(running);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("SIGTERM: stopping"), std::string::npos) << text;
  const json s = ReadJson(out / "study.json");
  int interrupted = 0;
  for (const json& c : s["cells"]) {
    EXPECT_NE(c["status"], "running") << c.dump();
    interrupted += c["status"] == "interrupted";
  }
  EXPECT_GE(interrupted, 1) << s.dump(1);
  const sd_test::RunResult resumed = sd_test::Sumodrive(StudyCommand(out, "--resume --jobs 2", study));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(ReadJson(out / "study.json")["progress"]["done"], 4);
}

TEST_F(StudyRunnerTest, ATrainingRowTrainsThenScoresItsCheckpoint) {
  const std::string tiny = std::string(SD_SOURCE_DIR) + "/tests/rl/data/ppo_tiny.yaml";
  const fs::path study = dir_ / "train_study.yaml";
  // dt 0.5: the policy of one update stands until its episode ends blocked after 180 s, 360
  // steps instead of 1800.
  std::ofstream(study) << "base: " << tiny
                       << "\nset:\n  ppo.total_steps: 32\n  scenario.routes: [town01_train_00]\n  dt: 0.5\n"
                       << "agents:\n  - {name: tiny, train: " << tiny << "}\n";
  const fs::path out = dir_ / "trained";
  const sd_test::RunResult r = sd_test::Sumodrive("study --config " + study.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path cell = out / "cells" / "tiny";
  const json s = ReadJson(out / "study.json");
  ASSERT_EQ(s["cells"][0]["status"], "done");
  const json training = s["cells"][0]["training"];
  EXPECT_EQ(training["status"], "done");
  EXPECT_EQ(training["steps"], 32);
  const fs::path train = out / training["path"].get<std::string>();
  EXPECT_TRUE(fs::exists(train / "train" / "last.pt"));
  EXPECT_TRUE(fs::exists(train / "train_config.yaml"));
  const json summary = ReadJson(cell / "batch" / "summary.json");
  EXPECT_EQ(summary["agent"], "ppo:" + (out / training["checkpoint"].get<std::string>()).string());
  EXPECT_EQ(summary["episodes"].size(), 1u);
}

}  // namespace

namespace {

const std::string kPaperSmoke = std::string(SD_SOURCE_DIR) + "/experiments/studies/paper_smoke.yaml";

// study.json without any timing field (the trainings' wall times too).
json PaperWithoutTiming(json s) {
  s = WithoutTiming(s);
  for (json& c : s["cells"])
    if (c.contains("training")) c["training"].erase("wall_seconds");
  return s;
}

std::string ReadText(const fs::path& f) {
  std::ifstream in(f);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The paper's smoke study (2 rows x 2 training seeds x 2 towns, 2 trainings), run once,
// uninterrupted, for every test of the suite.
// Polls OUT until at least `done` cells are done and a training runs (its train.log there, no
// done.json); false after 120 s.
bool WaitForRunningTraining(const fs::path& out, int done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const json s = ReadJson(out / "study.json");
    if (!s.is_object() || s["progress"]["done"].get<int>() < done || !fs::is_directory(out / "trainings")) continue;
    for (const auto& t : fs::directory_iterator(out / "trainings"))
      if (fs::exists(t.path() / "train.log") && !fs::exists(t.path() / "done.json")) return true;
  }
  return false;
}

class PaperSmokeStudyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(sd_test::StudyTempDir("paper"));
    ref_ = new sd_test::RunResult(
        sd_test::Sumodrive("study --config " + kPaperSmoke + " --out " + (*dir_ / "ref").string() + " --jobs 2"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete ref_;
  }
  static fs::path* dir_;
  static sd_test::RunResult* ref_;
};
fs::path* PaperSmokeStudyTest::dir_ = nullptr;
sd_test::RunResult* PaperSmokeStudyTest::ref_ = nullptr;

TEST_F(PaperSmokeStudyTest, EachTrainingRunsOnceAndEveryCellScoresItsSeedsCheckpoint) {
  ASSERT_EQ(ref_->status, 0) << ref_->output;
  const fs::path out = *dir_ / "ref";
  const json s = ReadJson(out / "study.json");
  ASSERT_EQ(s["cells"].size(), 8u);
  std::map<int, std::string> training_of_seed;
  for (const json& c : s["cells"]) {
    ASSERT_EQ(c["status"], "done") << c.dump();
    const int seed = c["point"]["ppo.seed"];
    const std::string path = c["training"]["path"];
    if (!training_of_seed.count(seed)) training_of_seed[seed] = path;
    EXPECT_EQ(path, training_of_seed[seed]) << c["name"];  // both rows, both towns: one training per seed
    EXPECT_EQ(c["training"]["steps"], 32) << c.dump();
    const json summary = ReadJson(out / "cells" / c["name"].get<std::string>() / "batch" / "summary.json");
    EXPECT_EQ(summary["agent"], "ppo:" + (out / c["training"]["checkpoint"].get<std::string>()).string()) << c["name"];
    EXPECT_EQ(c["training"]["checkpoint"].get<std::string>().rfind(path + "/train/", 0), 0u) << c.dump();
  }
  ASSERT_EQ(training_of_seed.size(), 2u);
  EXPECT_NE(training_of_seed[0], training_of_seed[1]);
  std::size_t trainings = 0;
  for (std::size_t at = 0; (at = ref_->output.find("study: training ", at)) != std::string::npos; ++at) ++trainings;
  EXPECT_EQ(trainings, 2u) << ref_->output;
  // The swap row scores with gt_binary stop planes, the expert's cells with its own.
  EXPECT_NE(ReadText(out / "cells" / "expert_stop_binary__seed=1__network=town02" / "config.yaml").find("gt_binary"),
            std::string::npos);
  EXPECT_EQ(ReadText(out / "cells" / "expert__seed=1__network=town02" / "config.yaml").find("gt_binary"),
            std::string::npos);
}

TEST_F(PaperSmokeStudyTest, StudyMdHasThePapersTableAndPlots) {
  ASSERT_EQ(ref_->status, 0) << ref_->output;
  const fs::path out = *dir_ / "ref";
  const json rows = ReadJson(out / "study.json")["table"]["rows"];
  ASSERT_EQ(rows.size(), 2u);
  const std::string md = ReadText(out / "study.md");
  for (const json& r : rows) {
    ASSERT_EQ(r["values_done"], 2) << r.dump();
    char ds[64];
    std::snprintf(ds, sizeof ds, "| %s | 2/2 | %.3f ± %.3f |", r["agent"].get<std::string>().c_str(),
                  r["metrics"]["driving_score"]["mean"].get<double>(),
                  r["metrics"]["driving_score"]["std"].get<double>());
    EXPECT_NE(md.find(ds), std::string::npos) << ds << "\n" << md;
  }
  EXPECT_NE(md.find("0.778 ± 0.192"), std::string::npos) << md;
  EXPECT_NE(md.find("![learning_curves.png](learning_curves.png)"), std::string::npos) << md;
  EXPECT_GT(fs::file_size(out / "table_driving_score.png"), 1000u);
  EXPECT_GT(fs::file_size(out / "learning_curves.png"), 1000u);
}

TEST_F(PaperSmokeStudyTest, KillNineMidRunThenResumeEqualsTheUninterruptedStudy) {
  ASSERT_EQ(ref_->status, 0) << ref_->output;
  const fs::path out = *dir_ / "killed";
  const pid_t pid = StartStudy(kPaperSmoke, out, "1", *dir_ / "killed.log");
  ASSERT_GT(pid, 0);
  const bool mid_run = WaitForRunningTraining(out, 2);  // seed 0's training and cells done, seed 1's training running
  if (mid_run) std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(mid_run) << "the study never reached its second training:\n" << ReadText(*dir_ / "killed.log");
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study ended before it was killed";
  std::map<std::string, std::string> finished;  // cells and trainings done before the kill
  const json killed = ReadJson(out / "study.json");
  for (const json& c : killed["cells"]) {
    if (c["status"] == "done")
      finished["cells/" + c["name"].get<std::string>()] =
          ReadText(out / "cells" / c["name"].get<std::string>() / "exit.json");
    if (c["training"]["status"] == "done")
      finished[c["training"]["path"]] = ReadText(out / c["training"]["path"].get<std::string>() / "done.json");
  }
  ASSERT_GE(finished.size(), 3u) << killed.dump(1);  // seed 0's training and its first two cells
  const sd_test::RunResult resumed =
      sd_test::Sumodrive("study --config " + kPaperSmoke + " --out " + out.string() + " --resume --jobs 2");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  for (const auto& [name, text] : finished) {  // nothing finished is run again
    const bool training = name.rfind("trainings/", 0) == 0;
    EXPECT_EQ(ReadText(out / name / (training ? "done.json" : "exit.json")), text) << name;
    EXPECT_EQ(resumed.output.find(fs::path(name).filename().string()), std::string::npos) << name << " ran again:\n"
                                                                                          << resumed.output;
  }
  const json a = PaperWithoutTiming(ReadJson(*dir_ / "ref" / "study.json"));
  const json b = PaperWithoutTiming(ReadJson(out / "study.json"));
  EXPECT_EQ(a, b) << "uninterrupted:\n" << a.dump(1) << "\nresumed:\n" << b.dump(1);
}

}  // namespace
