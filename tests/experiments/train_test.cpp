// End-to-end tests of `sumodrive train` on the real stack (worker processes with libsumo on
// town01, LibTorch): resume equivalence, refusal of mismatched runs, the PPO agent in
// `batch`, and a worker killed mid-rollout being replaced.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_run.hpp"
#include "rl/vec_env.hpp"

namespace {
namespace fs = std::filesystem;
using sd_test::Sumodrive;
using sd_test::TempDir;
using sd_test::Write;

const std::string kTiny = std::string(SD_SOURCE_DIR) + "/tests/rl/data/ppo_tiny.yaml";

// One episode of a policy trained for one update: it stands until the monitor ends the episode
// blocked after 180 s, which at 0.5 s ticks is 360 steps (1800 at the default 0.1 s).
const std::string kUntrainedEval =
    "scenario: {network: town01, routes: test, route_limit: 1}\n"
    "traffic: {vehicles: 5, pedestrians: 5}\nseeds: [0]\ndt: 0.5\n";

std::vector<std::vector<std::string>> ReadCsv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::string Column(const std::vector<std::vector<std::string>>& rows, std::size_t row, const std::string& name) {
  for (std::size_t k = 0; k < rows[0].size(); ++k)
    if (rows[0][k] == name) return rows.at(row).at(k);
  return "?";
}

// Runs a and b (three updates each, b stopped and resumed): the same parameters after every
// update and the same episodes. Returns a's train log and episodes.
struct RunLogs {
  std::vector<std::vector<std::string>> train, episodes;
};
RunLogs ExpectSameThreeUpdates(const fs::path& a, const fs::path& b) {
  RunLogs l{ReadCsv(a / "train_log.csv"), ReadCsv(a / "episodes.csv")};
  const auto tb = ReadCsv(b / "train_log.csv");
  EXPECT_EQ(l.train.size(), 4u);  // header + 3 updates
  EXPECT_EQ(tb.size(), 4u);
  for (std::size_t u = 1; u < std::min(l.train.size(), tb.size()); ++u)
    EXPECT_EQ(Column(l.train, u, "params_hash"), Column(tb, u, "params_hash")) << "update " << u;
  EXPECT_EQ(l.episodes, ReadCsv(b / "episodes.csv"));
  return l;
}

TEST(Train, StopAndResumeGivesTheSameParametersAsOneRun) {
  const fs::path a = TempDir("train_a"), b = TempDir("train_b");
  auto r = Sumodrive("train --quiet --config " + kTiny + " --out " + (a / "run").string() + " --updates 3");
  ASSERT_EQ(r.status, 0) << r.output;
  r = Sumodrive("train --quiet --config " + kTiny + " --out " + (b / "run").string() + " --updates 2");
  ASSERT_EQ(r.status, 0) << r.output;
  r = Sumodrive("train --quiet --config " + kTiny + " --out " + (b / "run").string() + " --updates 3 --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto ra = ReadCsv(a / "run" / "train_log.csv"), rb = ReadCsv(b / "run" / "train_log.csv");
  ASSERT_EQ(ra.size(), 4u);  // header + 3 updates
  ASSERT_EQ(rb.size(), 4u);
  for (std::size_t u = 1; u <= 3; ++u) {
    EXPECT_EQ(Column(ra, u, "params_hash"), Column(rb, u, "params_hash")) << "update " << u;
    EXPECT_EQ(Column(ra, u, "env_steps"), Column(rb, u, "env_steps"));
  }
  EXPECT_NE(Column(ra, 1, "params_hash"), Column(ra, 3, "params_hash"));  // it did learn something
  for (const char* f : {"last.pt", "best.pt", "learning_curve.png"}) EXPECT_TRUE(fs::exists(a / "run" / f)) << f;
  const auto ea = ReadCsv(a / "run" / "episodes.csv");
  EXPECT_GT(ea.size(), 3u);                            // episodes ended (and restarted) inside the rollouts
  EXPECT_EQ(ea, ReadCsv(b / "run" / "episodes.csv"));  // the same episodes, in the same order
  // A second run into the same folder without --resume is refused.
  r = Sumodrive("train --quiet --config " + kTiny + " --out " + (a / "run").string() + " --updates 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
}

TEST(Train, ResumeWithAnotherObservationIsRefusedWithTheDifference) {
  const fs::path d = TempDir("train_mismatch");
  auto r = Sumodrive("train --quiet --config " + kTiny + " --out " + (d / "run").string() + " --updates 1");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(kTiny);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text += "observation: {stop_zone: off}\n";
  const fs::path other = Write(d / "other.yaml", text);
  r = Sumodrive("train --quiet --config " + other.string() + " --out " + (d / "run").string() +
                " --updates 2 --resume");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("15x48x48"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("11x48x48"), std::string::npos) << r.output;
}

// stop_zone: measurement_binary: no stop planes, a 7th measurement; the checkpoint records the
// width, batch evaluates with it, and a config that asks this policy for stop planes is refused.
TEST(Train, MeasurementBinaryTrainsEvaluatesAndRefusesAnotherWidth) {
  const fs::path d = TempDir("train_measurement_binary");
  std::ifstream in(kTiny);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const fs::path cfg = Write(d / "mb.yaml", text + "observation: {stop_zone: measurement_binary}\n");
  auto r = Sumodrive("train --quiet --config " + cfg.string() + " --out " + (d / "run").string() + " --updates 1");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream meta_in(d / "run" / "last.pt", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(meta_in)), {});
  EXPECT_NE(bytes.find("measurement_binary"), std::string::npos);  // the checkpoint records the source
  const fs::path ok = Write(d / "eval.yaml", kUntrainedEval);
  const std::string agent = " --agent ppo:" + (d / "run" / "last.pt").string();
  r = Sumodrive("batch --quiet --config " + ok.string() + agent + " --out " + (d / "eval").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream sin(d / "eval" / "summary.json");
  EXPECT_GT(nlohmann::json::parse(sin)["episodes"][0]["steps"].get<long>(), 0);
  const fs::path other = Write(d / "other.yaml", kUntrainedEval + "observation: {stop_zone: gt_binary}\n");
  r = Sumodrive("batch --quiet --config " + other.string() + agent + " --out " + (d / "eval2").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("observation.stop_zone"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("other.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "eval2" / "summary.json"));
}

TEST(Train, ImitationLabelsComeFromTheWorkersAutopilotAndDecay) {
  const fs::path d = TempDir("train_imitation");
  std::ifstream in(kTiny);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text += "  imitation_coef: 2.0\n  imitation_decay_steps: 64\n";  // 2 updates of 2 x 16 steps
  const fs::path cfg = Write(d / "imitate.yaml", text);
  auto r = Sumodrive("train --quiet --config " + cfg.string() + " --out " + (d / "im").string() + " --updates 3");
  ASSERT_EQ(r.status, 0) << r.output;
  r = Sumodrive("train --quiet --config " + kTiny + " --out " + (d / "plain").string() + " --updates 1");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto im = ReadCsv(d / "im" / "train_log.csv"), plain = ReadCsv(d / "plain" / "train_log.csv");
  ASSERT_EQ(im.size(), 4u);
  EXPECT_DOUBLE_EQ(std::stod(Column(im, 1, "imitation_coef")), 2.0);
  EXPECT_DOUBLE_EQ(std::stod(Column(im, 2, "imitation_coef")), 1.0);
  EXPECT_DOUBLE_EQ(std::stod(Column(im, 3, "imitation_coef")), 0.0);
  // Labels arrived (a finite, non-zero negative log-likelihood) and the policy moved towards
  // them; without imitation no labels are requested.
  const double first = std::stod(Column(im, 1, "imitation_loss")), second = std::stod(Column(im, 2, "imitation_loss"));
  EXPECT_NE(first, 0.0);
  EXPECT_LT(second, first);
  EXPECT_DOUBLE_EQ(std::stod(Column(plain, 1, "imitation_loss")), 0.0);
  EXPECT_NE(Column(im, 1, "params_hash"), Column(plain, 1, "params_hash"));
}

// ppo.expert_envs: 1 of 2: env 0 executes the autopilot's labels. Its episodes are logged as
// driver=autopilot and kept out of the window's means in train_log.csv, and "2 updates, stop,
// resume for 1" still equals "3 updates".
TEST(Train, ExpertEnvsDriveByTheAutopilotAndResumeExactly) {
  const fs::path d = TempDir("train_expert_envs");
  std::ifstream in(kTiny);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const fs::path cfg = Write(d / "expert.yaml", text + "  imitation_coef: 1.0\n  expert_envs: 1\n");
  const std::string train = "train --quiet --config " + cfg.string() + " --out ";
  auto r = Sumodrive(train + (d / "a").string() + " --updates 3");
  ASSERT_EQ(r.status, 0) << r.output;
  r = Sumodrive(train + (d / "b").string() + " --updates 2");
  ASSERT_EQ(r.status, 0) << r.output;
  r = Sumodrive(train + (d / "b").string() + " --updates 3 --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  const RunLogs logs = ExpectSameThreeUpdates(d / "a", d / "b");
  const auto &ta = logs.train, &ep = logs.episodes;
  ASSERT_EQ(ta.size(), 4u);
  ASSERT_GT(ep.size(), 1u);
  ASSERT_EQ(ep[0].back(), "driver");
  int autopilot = 0, policy = 0;
  double policy_return = 0, all_return = 0;
  for (std::size_t k = 1; k < ep.size(); ++k) {
    const bool expert = Column(ep, k, "env") == "0";
    EXPECT_EQ(Column(ep, k, "driver"), expert ? "autopilot" : "policy") << k;
    const double ret = std::stod(Column(ep, k, "return"));
    all_return += ret;
    if (!expert) policy_return += ret;
    ++(expert ? autopilot : policy);
  }
  ASSERT_GT(autopilot, 0);
  ASSERT_GT(policy, 0);
  // The window (under 100 episodes here) holds the policy's episodes only, and that matters:
  // the autopilot's episodes have another mean return.
  const double window = std::stod(Column(ta, 3, "episode_return"));
  EXPECT_NEAR(window, policy_return / policy, 2e-3);
  EXPECT_GT(std::abs(window - all_return / (autopilot + policy)), 1e-2);
}

// ppo.pretrain_updates: 2, pretrain_steps: 200: both envs drive the autopilot for 2 updates
// (driver=autopilot), behaviour cloning runs after the second (cloning_log.csv), then PPO. A run
// stopped inside the phase saves nothing, and starting it again, stopping right after the phase
// and resuming gives the parameters and episodes of one uninterrupted run.
TEST(Train, PretrainClonesTheAutopilotThenResumesExactly) {
  const fs::path d = TempDir("train_pretrain");
  std::ifstream in(kTiny);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const fs::path cfg = Write(d / "bc.yaml", text +
                                                "  pretrain_updates: 2\n  pretrain_steps: 200\n"
                                                "observation: {previous_action: false}\n");
  const std::string train = "train --quiet --config " + cfg.string() + " --out ";
  auto r = Sumodrive(train + (d / "a").string() + " --updates 3");
  ASSERT_EQ(r.status, 0) << r.output;
  r = Sumodrive(train + (d / "b").string() + " --updates 1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(d / "b" / "last.pt"));  // stopped inside the phase
  r = Sumodrive(train + (d / "b").string() + " --updates 2 --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(d / "b" / "last.pt"));
  EXPECT_TRUE(fs::exists(d / "b" / "cloned.pt"));
  r = Sumodrive(train + (d / "b").string() + " --updates 3 --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  const RunLogs logs = ExpectSameThreeUpdates(d / "a", d / "b");
  const auto &ta = logs.train, &ep = logs.episodes;
  ASSERT_EQ(ta.size(), 4u);
  EXPECT_NE(Column(ta, 1, "params_hash"), Column(ta, 2, "params_hash"));  // cloned after update 2
  EXPECT_NE(Column(ta, 2, "params_hash"), Column(ta, 3, "params_hash"));  // then PPO
  EXPECT_GT(std::stod(Column(ta, 2, "learn_samples_per_s")), 0.0);
  int in_phase = 0, after = 0;
  for (std::size_t k = 1; k < ep.size(); ++k) {
    const bool phase = std::stoi(Column(ep, k, "update")) <= 2;
    EXPECT_EQ(Column(ep, k, "driver"), phase ? "autopilot" : "policy") << k;
    ++(phase ? in_phase : after);
  }
  EXPECT_GT(in_phase, 0);
  EXPECT_GT(after, 0);
  const auto cl = ReadCsv(d / "a" / "cloning_log.csv");
  ASSERT_EQ(cl.size(), 3u);  // header, steps 100 and 200
  EXPECT_EQ(cl[2][0], "200");
  EXPECT_LT(std::stod(cl[2][1]), std::stod(cl[1][1]));  // the loss fell
  std::ifstream ck(d / "a" / "last.pt", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(ck)), {});
  EXPECT_NE(bytes.find("\"previous_action\":false"), std::string::npos);  // batch drives it the same way
}

TEST(Train, BatchEvaluatesAPpoCheckpointWithItsObservation) {
  const fs::path d = TempDir("train_batch");
  auto r = Sumodrive("train --quiet --config " + kTiny + " --out " + (d / "run").string() + " --updates 1");
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path cfg = Write(d / "eval.yaml", kUntrainedEval);
  r = Sumodrive("batch --quiet --config " + cfg.string() + " --agent ppo:" + (d / "run" / "last.pt").string() +
                " --out " + (d / "eval").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(d / "eval" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["agent"].get<std::string>().rfind("ppo:", 0), 0u);
  ASSERT_EQ(s["episodes"].size(), 1u);
  EXPECT_GT(s["episodes"][0]["steps"].get<long>(), 0);
  // A damaged checkpoint is refused before any episode.
  const fs::path cut = d / "cut.pt";
  {
    std::ifstream f(d / "run" / "last.pt", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), {});
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 4000);
  }
  r = Sumodrive("batch --quiet --config " + cfg.string() + " --agent ppo:" + cut.string() + " --out " +
                (d / "eval2").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("cut.pt"), std::string::npos) << r.output;
}

TEST(VecEnv, AWorkerKilledMidRolloutIsReplaced) {
  sd::ObservationShape shape{15, 48, 48, 6};
  sd::VecEnv venv({std::string(SD_BINARY_DIR) + "/sumodrive", "ppo-worker", "--config", kTiny}, 2, shape, 60.0);
  venv.Reset({0, 1}, {{1, 0, 2, 2}, {2, 1, 2, 2}});
  std::vector<std::array<float, 2>> go = {{{0.5f, 0.f}}, {{0.5f, 0.f}}};
  for (int k = 0; k < 5; ++k) {
    const auto died = venv.Step(go);
    EXPECT_FALSE(died[0] || died[1]);
  }
  const long tick1 = venv.slot(1).tick;
  const pid_t old = venv.pid(0);
  ASSERT_EQ(::kill(old, SIGKILL), 0);
  const auto died = venv.Step(go);
  EXPECT_TRUE(died[0]);
  EXPECT_FALSE(died[1]);
  EXPECT_EQ(venv.restarts(), 1);
  EXPECT_NE(venv.pid(0), old);
  EXPECT_EQ(venv.slot(1).tick, tick1 + 1);  // the other worker went on
  venv.Reset({0}, {{3, 2, 2, 2}});
  EXPECT_EQ(venv.slot(0).tick, 0);
  EXPECT_FALSE(venv.Step(go)[0]);
  EXPECT_EQ(venv.slot(0).tick, 1);
}

}  // namespace

namespace {

TEST(Train, SigintFinishesTheUpdateSavesAndResumes) {
  const fs::path d = TempDir("train_sigint");
  const std::string run = (d / "run").string();
  const std::string cmd = std::string(SD_BINARY_DIR) + "/sumodrive train --quiet --config " + kTiny + " --out " + run +
                          " --updates 1000 > " + (d / "log.txt").string() + " 2>&1 & echo $!";
  std::FILE* p = popen(cmd.c_str(), "r");
  char buf[64] = {0};
  ASSERT_TRUE(std::fgets(buf, sizeof(buf), p));
  pclose(p);
  const pid_t pid = std::atoi(buf);
  // Wait for the first update's row, then interrupt.
  const fs::path csv = fs::path(run) / "train_log.csv";
  for (int k = 0; k < 600 && ReadCsv(csv).size() < 2; ++k) usleep(100000);
  ASSERT_GE(ReadCsv(csv).size(), 2u);
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int st = 0;
  for (int k = 0; k < 300; ++k) {  // not our child: poll until it is gone
    if (::kill(pid, 0) != 0) break;
    usleep(100000);
  }
  EXPECT_NE(::kill(pid, 0), 0) << "train did not stop on SIGINT";
  (void)st;
  const auto rows = ReadCsv(csv);
  ASSERT_GE(rows.size(), 2u);
  EXPECT_LT(rows.size(), 1001u);
  const long updates = std::stol(Column(rows, rows.size() - 1, "update"));
  // last.pt holds the last finished update: resuming continues from it.
  auto r = Sumodrive("train --config " + kTiny + " --out " + run + " --updates " + std::to_string(updates + 1) +
                     " --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("resuming"), std::string::npos) << r.output;
  EXPECT_EQ(ReadCsv(csv).size(), static_cast<std::size_t>(updates + 2));
}

}  // namespace
