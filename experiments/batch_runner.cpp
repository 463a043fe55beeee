#include "experiments/batch_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/agent_factory.hpp"
#include "experiments/batch_summary.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/expect_check.hpp"
#include "experiments/route_set.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string Duration(double s) {
  char buf[32];
  const int m = static_cast<int>(s / 60);
  std::snprintf(buf, sizeof(buf), "%dm%02ds", m, static_cast<int>(s) - 60 * m);
  return buf;
}

// The progress line of the k-th of `planned` episodes (stderr).
void PrintProgress(int k, int planned, const std::string& route, int seed, const EpisodeResult& r, double eta_s) {
  std::fprintf(stderr, "[%d/%d] %s seed %d: DS %.3f RC %.3f IS %.3f (%s) %ld steps, %.0f steps/s, ETA %s\n", k, planned,
               route.c_str(), seed, r.score.driving_score, r.score.route_completion, r.score.infraction_score,
               r.end.c_str(), r.steps, r.steps / std::max(1e-9, r.wall_seconds), Duration(eta_s).c_str());
}

// Every route x seed not yet in `summary`, seed by seed, each recorded as soon as it ends.
void RunEpisodes(DrivingEnv& env, Agent& agent, const std::vector<Route>& routes, const std::vector<int>& seeds,
                 bool quiet, BatchSummary& summary) {
  const int planned = summary.planned();
  const auto t0 = std::chrono::steady_clock::now();
  int k = 0, ran = 0;
  for (int seed : seeds)
    for (const Route& route : routes) {
      ++k;
      if (summary.Finished(route.name, seed)) continue;
      summary.MarkRunning(route.name, seed);
      EpisodeResult r = RunEpisode(env, agent, route, seed);
      summary.Add(r);
      ++ran;
      summary.Write();
      if (!quiet) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = el / ran * (planned - k);
        PrintProgress(k, planned, route.name, seed, r, eta);
      }
    }
}

// Prints the mean scores and each missed `expect:` bound of the config; the exit status (0, or
// 1 when a bound is missed).
int CheckExpectations(const ExperimentConfig& config, const BatchSummary& summary) {
  const json agg = summary.Aggregate();
  std::fprintf(stderr, "mean DS %.3f  RC %.3f  IS %.3f over %zu episodes -> %s\n",
               agg["driving_score"]["mean"].get<double>(), agg["route_completion"]["mean"].get<double>(),
               agg["infraction_score"]["mean"].get<double>(), summary.episodes().size(), summary.path().c_str());
  const std::vector<MissedExpectation> missed = MissedExpectations(agg, config.expect);
  for (const MissedExpectation& m : missed) std::fprintf(stderr, "expect: %s\n", DescribeMiss(m).c_str());
  return missed.empty() ? 0 : 1;
}

}  // namespace

int RunBatch(const BatchOptions& opt) {
  ExperimentConfig config = LoadExperimentConfig(opt.config_file);
  std::unique_ptr<Agent> agent = MakeAgent(opt.agent, config);
  const std::vector<int> seeds = opt.seeds.empty() ? config.seeds : opt.seeds;
  const std::string out = opt.out_dir.empty() ? (fs::path("runs") / config.name).string() : opt.out_dir;
  fs::create_directories(out);

  // Batch evaluation always uses the leaderboard's terminations.
  config.env.monitors = DefaultLeaderboardMonitors();
  DrivingEnv env(config.env);
  const std::vector<Route> routes = PlanRoutes(config, env.traffic());

  BatchSummary summary(config, opt.agent, out, static_cast<int>(routes.size() * seeds.size()));
  if (opt.resume) summary.Resume();
  RunEpisodes(env, *agent, routes, seeds, opt.quiet, summary);
  summary.Write();
  summary.ClearRunning();
  return CheckExpectations(config, summary);
}

}  // namespace sd
