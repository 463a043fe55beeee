#include "experiments/batch_summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "core/config_error.hpp"
#include "temp_folder.hpp"

namespace sd {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// A config as the batch has it after loading (the fingerprint reads the file again).
ExperimentConfig Config(const fs::path& dir, const std::string& yaml = "seeds: [0]\n") {
  ExperimentConfig c;
  c.file = (dir / "c.yaml").string();
  std::ofstream(c.file) << yaml;
  c.name = "c";
  c.network = "town01.net.xml";
  return c;
}

EpisodeResult Episode(const std::string& route, int seed, double ds) {
  EpisodeResult r;
  r.route = route;
  r.seed = seed;
  r.end = "completed";
  r.score = ScoreRoute({}, 1.0, 0.0);
  r.score.driving_score = ds;
  r.score.infraction_score = ds;
  r.steps = 10;
  return r;
}

json ReadJson(const fs::path& f) {
  std::ifstream in(f);
  return json::parse(in);
}

TEST(BatchSummary, ResumeRestoresTheEpisodesAndTheRunFromEpisodesJsonl) {
  sd_test::TempFolder d("summary_resume");
  const ExperimentConfig config = Config(d.path());
  json first_run;
  {
    BatchSummary s(config, "autopilot", d.path().string(), 3);
    s.Start(false);
    s.Add(Episode("a", 0, 0.5));
    s.Add(CrashedEpisode("b", 0, SIGABRT, {"Assertion 'false' failed"}));
    first_run = ReadJson(d.path() / "summary.json")["run"];
  }  // no Write after the Adds: episodes.jsonl alone has them
  BatchSummary again(config, "autopilot", d.path().string(), 3);
  again.Start(true);
  ASSERT_EQ(again.episodes().size(), 2u);
  EXPECT_TRUE(again.Finished("a", 0));
  EXPECT_TRUE(again.Finished("b", 0));
  EXPECT_FALSE(again.Finished("a", 1));
  const json s = ReadJson(d.path() / "summary.json");
  EXPECT_EQ(s["run"], first_run);  // the start of the first invocation
  EXPECT_EQ(s["episodes"][1]["crash"]["signal"], "SIGABRT");
  EXPECT_EQ(s["episodes"][1]["crash"]["last_stderr"][0], "Assertion 'false' failed");
  EXPECT_EQ(s["aggregate"]["crashed"], 1);
  EXPECT_DOUBLE_EQ(s["aggregate"]["infraction_score"]["mean"].get<double>(), 0.25);  // the crash scores IS 0
}

TEST(BatchSummary, WithoutResumeTheFolderStartsOver) {
  sd_test::TempFolder d("summary_fresh");
  const ExperimentConfig config = Config(d.path());
  {
    BatchSummary s(config, "autopilot", d.path().string(), 1);
    s.Start(false);
    s.Add(Episode("a", 0, 1));
  }
  BatchSummary s(config, "autopilot", d.path().string(), 1);
  s.Start(false);
  EXPECT_TRUE(s.episodes().empty());
  EXPECT_TRUE(ReadJson(d.path() / "summary.json")["episodes"].empty());
}

// A folder written before episodes.jsonl existed: its summary.json's episodes are resumed.
TEST(BatchSummary, ResumeReadsAFolderWrittenBeforeEpisodesJsonl) {
  sd_test::TempFolder d("summary_legacy");
  const ExperimentConfig config = Config(d.path());
  {
    BatchSummary s(config, "autopilot", d.path().string(), 2);
    s.Start(false);
    s.Add(Episode("a", 0, 1));
    s.Write();
  }
  fs::remove(d.path() / "episodes.jsonl");
  BatchSummary s(config, "autopilot", d.path().string(), 2);
  s.Start(true);
  ASSERT_EQ(s.episodes().size(), 1u);
  EXPECT_TRUE(s.Finished("a", 0));
  EXPECT_TRUE(fs::exists(d.path() / "episodes.jsonl"));  // the record is rebuilt
}

TEST(BatchSummary, ResumeWithAnotherConfigIsRefusedNamingTheRecord) {
  sd_test::TempFolder d("summary_other");
  const ExperimentConfig config = Config(d.path());  // kept by reference
  {
    BatchSummary s(config, "autopilot", d.path().string(), 1);
    s.Start(false);
  }
  fs::remove(d.path() / "summary.json");  // episodes.jsonl's header alone must refuse it
  const ExperimentConfig other = Config(d.path(), "seeds: [0, 1]\n");
  BatchSummary s(other, "autopilot", d.path().string(), 2);
  try {
    s.Start(true);
    FAIL() << "another config's folder was resumed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), (d.path() / "episodes.jsonl").string());
    EXPECT_NE(e.problem().find("another config"), std::string::npos) << e.what();
  }
}

// Recording an episode appends one line: its cost does not grow with the episodes before it
// (the summaries are rebuilt at most every few seconds). Prints the measured cost.
TEST(BatchSummary, RecordingAnEpisodeCostsTheSameLateInARun) {
  sd_test::TempFolder d("summary_cost");
  const ExperimentConfig config = Config(d.path());  // kept by reference
  BatchSummary s(config, "autopilot", d.path().string(), 400);
  s.Start(false);
  using Clock = std::chrono::steady_clock;
  auto add = [&](int from, int to) {
    const auto t0 = Clock::now();
    for (int k = from; k < to; ++k) {
      s.Add(Episode("r" + std::to_string(k), 0, 1));
      s.WriteIfDue();
    }
    return std::chrono::duration<double>(Clock::now() - t0).count() / (to - from);
  };
  const double first = add(0, 100);
  add(100, 300);
  const double last = add(300, 400);
  std::printf("recording an episode: %.2f ms (episodes 1-100), %.2f ms (301-400)\n", first * 1e3, last * 1e3);
  EXPECT_LT(last, 3 * first + 2e-3);  // fsync jitter aside, flat
  std::ifstream in(d.path() / "episodes.jsonl");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 401);
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// The traffic-light metrics: rates from the summed counts, overshoot over every stop at red,
// the classifier's precision/recall/F1 from its summed confusion counts.
TEST(BatchSummary, SignalMetricsAggregateFromTheEpisodesCounts) {
  sd_test::TempFolder d("summary_signals");
  const ExperimentConfig config = Config(d.path());
  BatchSummary s(config, "autopilot", d.path().string(), 3);
  s.Start(false);
  SignalReport a, b;
  a.distance_m = 1500, a.signals_passed = 3, a.red_runs = 1, a.stops_at_red = 1, a.overshoot_mean_m = 0.6;
  a.overshoot_max_m = 0.6, a.stopped_at_red_s = 20, a.classifier_ran = true, a.classifier_tp = 8, a.classifier_fp = 2;
  b.distance_m = 500, b.signals_passed = 1, b.red_runs = 1, b.stops_at_red = 3, b.overshoot_mean_m = 0.2;
  b.overshoot_max_m = 0.4, b.stopped_at_red_s = 10, b.dilemma_events = 1, b.dilemma_ran_red = 1;
  b.classifier_ran = true, b.classifier_fn = 8;
  a.traffic = {true, 30, 900.0, 60.0, 90.0, 10, 2};  // 30 vehicles, 900 s, 10 passes of 2 junctions
  b.traffic = {true, 10, 900.0, 20.0, 30.0, 6, 2};
  EpisodeResult ea = Episode("a", 0, 1.0), eb = Episode("b", 0, 1.0);
  ea.signals = SignalsToJson(a);
  eb.signals = SignalsToJson(b);
  s.Add(ea);
  s.Add(eb);
  s.Add(CrashedEpisode("c", 0, SIGSEGV, {}));  // no signal metrics: left out
  const json g = s.Aggregate().at("signals");
  EXPECT_DOUBLE_EQ(g["red_runs_per_km"].get<double>(), 1.0);      // 2 runs over 2 km
  EXPECT_DOUBLE_EQ(g["red_runs_per_signal"].get<double>(), 0.5);  // over 4 signals
  EXPECT_DOUBLE_EQ(g["overshoot_mean_m"].get<double>(), 0.3);     // (0.6 + 3 x 0.2) / 4
  EXPECT_DOUBLE_EQ(g["overshoot_max_m"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(g["stopped_at_red_s_per_episode"].get<double>(), 15.0);
  EXPECT_EQ(g["dilemma_ran_red"].get<double>(), 1);
  EXPECT_DOUBLE_EQ(g["classifier_precision"].get<double>(), 0.8);              // 8 / (8 + 2)
  EXPECT_DOUBLE_EQ(g["classifier_recall"].get<double>(), 0.5);                 // 8 / (8 + 8)
  EXPECT_DOUBLE_EQ(g["traffic_waiting_s"].get<double>(), 2.0);                 // 80 s / 40 vehicles
  EXPECT_DOUBLE_EQ(g["traffic_time_loss_s"].get<double>(), 3.0);               // 120 s / 40 vehicles
  EXPECT_DOUBLE_EQ(g["traffic_junction_vehicles_per_h"].get<double>(), 16.0);  // 16 / (2 x 0.5 h)
  // Read back from the folder (resume), the episodes keep their metrics.
  BatchSummary again(config, "autopilot", d.path().string(), 3);
  again.Start(true);
  EXPECT_EQ(again.Aggregate().at("signals"), g);
}

}  // namespace
}  // namespace sd
