#include "experiments/batch_runner.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/batch_scene.hpp"
#include "experiments/batch_summary.hpp"
#include "experiments/episode_process.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/expect_check.hpp"
#include "experiments/junit_report.hpp"
#include "experiments/run_fingerprint.hpp"
#include "experiments/run_lock.hpp"
#include "experiments/stop_signal.hpp"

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

// The progress line of a crashed episode (printed even with --quiet).
void PrintCrash(int k, int planned, const std::string& route, int seed, const EpisodeResult& r) {
  std::fprintf(stderr, "[%d/%d] %s seed %d: crashed (%s): recorded with DS 0, IS 0; the batch goes on\n", k, planned,
               route.c_str(), seed, SignalName(r.crash_signal));
}

// The worker's answer for one episode as the result to record; RuntimeFailure when it is not
// the episode asked for.
EpisodeResult Recorded(const EpisodeOutcome& o, const std::string& route, int seed) {
  if (o.kind == EpisodeOutcome::Kind::Crashed) return CrashedEpisode(route, seed, o.signal, o.last_stderr);
  if (o.result.route != route || o.result.seed != seed)
    throw RuntimeFailure("the episode worker ran " + o.result.route + " seed " + std::to_string(o.result.seed) +
                         " when asked for " + route + " seed " + std::to_string(seed));
  return o.result;
}

// Every route x seed not yet in `summary`, seed by seed, each in the worker process and
// recorded as soon as it ends. Returns the signal that stopped the batch, or 0.
int RunEpisodes(EpisodeProcess& worker, const std::vector<Route>& routes, const std::vector<int>& seeds, bool quiet,
                BatchSummary& summary) {
  const int planned = summary.planned();
  const auto t0 = std::chrono::steady_clock::now();
  int k = 0, ran = 0;
  for (int seed : seeds)
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const std::string& route = routes[i].name;
      ++k;
      if (summary.Finished(route, seed)) continue;
      if (StopSignal::received()) return StopSignal::received();
      const EpisodeOutcome o = worker.Run(static_cast<int>(i), seed);
      if (o.kind == EpisodeOutcome::Kind::Interrupted) return o.signal;
      const EpisodeResult r = Recorded(o, route, seed);
      summary.Add(r);
      summary.WriteIfDue();
      ++ran;
      if (r.crash_signal != 0) {
        PrintCrash(k, planned, route, seed, r);
      } else if (!quiet) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        PrintProgress(k, planned, route, seed, r, el / ran * (planned - k));
      }
    }
  return 0;
}

// Prints the mean scores, each missed `expect:` bound of the config and each episode that
// missed an `expect.episode:` bound; writes the JUnit report when asked; the exit status (0, or
// 1 when a bound is missed).
int CheckExpectations(const ExperimentConfig& config, const BatchSummary& summary, const std::string& junit) {
  const json agg = summary.Aggregate();
  std::fprintf(stderr, "mean DS %.3f  RC %.3f  IS %.3f over %zu episodes -> %s\n",
               agg["driving_score"]["mean"].get<double>(), agg["route_completion"]["mean"].get<double>(),
               agg["infraction_score"]["mean"].get<double>(), summary.episodes().size(), summary.path().c_str());
  const std::vector<MissedExpectation> missed = MissedExpectations(agg, config.expect);
  for (const MissedExpectation& m : missed) std::fprintf(stderr, "expect: %s\n", DescribeMiss(m).c_str());
  std::ifstream in(summary.path());
  const json written = json::parse(in);
  bool episode_missed = false;
  for (const json& e : written.at("episodes"))
    for (const MissedExpectation& m : MissedEpisodeExpectations(e, config.expect_episode)) {
      std::fprintf(stderr, "expect: %s seed %d: %s\n", e["route"].get<std::string>().c_str(), e["seed"].get<int>(),
                   DescribeEpisodeMiss(m).c_str());
      episode_missed = true;
    }
  if (!junit.empty()) WriteJunit(junit, written, config.expect, config.expect_episode);
  return missed.empty() && !episode_missed ? 0 : 1;
}

// Refuses a run of more episodes than --max-episodes (or none at all).
void CheckEpisodeCount(std::size_t routes, std::size_t seeds, int max_episodes) {
  const std::size_t n = routes * seeds;
  if (n == 0)
    throw ConfigError(
        "", "--seeds",
        "no episodes to run (" + std::to_string(routes) + " routes x " + std::to_string(seeds) + " seeds)");
  if (n > static_cast<std::size_t>(max_episodes))
    throw ConfigError("", "--max-episodes",
                      std::to_string(routes) + " routes x " + std::to_string(seeds) + " seeds = " + std::to_string(n) +
                          " episodes, more than " + std::to_string(max_episodes),
                      "split the run, or raise --max-episodes");
}

// Creates the --out folder; ConfigError naming it when it is a file, under a kernel file system
// or cannot be made.
std::string PrepareOutFolder(const std::string& out) {
  const fs::path p = fs::weakly_canonical(fs::absolute(out));
  for (const std::string root : {"/proc", "/sys", "/dev"})
    if (p.string() == root || p.string().rfind(root + "/", 0) == 0)
      throw ConfigError("", "--out", "'" + out + "' is under " + root + ", not a folder for results",
                        "give a folder on a disk");
  if (fs::exists(p) && !fs::is_directory(p))
    throw ConfigError("", "--out", "'" + out + "' is an existing file, not a folder",
                      "give a folder (it is created when missing)");
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) throw ConfigError("", "--out", "cannot create the folder '" + out + "': " + ec.message());
  return out;
}

std::string SelfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw RuntimeFailure("cannot find this program's path (/proc/self/exe) to start the episode worker");
  return p.string();
}

// The command line of the episode worker (experiments/batch_worker.hpp).
std::vector<std::string> WorkerArgv(const BatchOptions& opt, const json& fingerprint) {
  return {SelfExe(),       "batch-worker",
          "--config",      fs::absolute(opt.config_file).string(),
          "--agent",       opt.agent,
          "--fingerprint", fingerprint.dump(),
          "--result-fd",   "3"};
}

// SIGPIPE ignored for its lifetime.
struct IgnoredSigpipe {
  IgnoredSigpipe() { old = std::signal(SIGPIPE, SIG_IGN); }
  ~IgnoredSigpipe() { std::signal(SIGPIPE, old); }
  IgnoredSigpipe(const IgnoredSigpipe&) = delete;
  IgnoredSigpipe& operator=(const IgnoredSigpipe&) = delete;
  void (*old)(int);
};

}  // namespace

int RunBatch(const BatchOptions& opt) {
  StopSignal stop;  // from here SIGINT / SIGTERM end the batch cleanly (exit 130 / 143)
  // Bad input exits 2 here, before the folder exists or any episode runs.
  std::unique_ptr<BatchScene> scene = MakeBatchScene(opt.config_file, opt.agent);
  const ExperimentConfig& config = scene->config;
  const std::vector<int> seeds = opt.seeds.empty() ? config.seeds : opt.seeds;
  const std::vector<Route> routes = scene->routes;
  CheckEpisodeCount(routes.size(), seeds.size(), opt.max_episodes);
  scene->env.reset();  // the episodes run in the worker; its SUMO is its own
  scene->agent.reset();
  if (StopSignal::received()) return StopSignal::ExitStatus(StopSignal::received());
  const std::string out =
      PrepareOutFolder(opt.out_dir.empty() ? (fs::path("runs") / config.name).string() : opt.out_dir);
  RunLock lock(out);

  BatchSummary summary(config, opt.agent, out, static_cast<int>(routes.size() * seeds.size()));
  summary.Start(opt.resume);
  const IgnoredSigpipe no_sigpipe;  // a worker that died makes writes to it fail, not kill us
  EpisodeProcess worker(WorkerArgv(opt, RunFingerprint(config, opt.agent)));
  int stopped = 0;
  try {
    stopped = RunEpisodes(worker, routes, seeds, opt.quiet, summary);
  } catch (...) {
    summary.Write();  // what finished is kept; episodes.jsonl has it already
    throw;
  }
  summary.Write();
  if (stopped != 0) {
    std::fprintf(stderr,
                 "batch: stopped by %s with %zu of %d episodes recorded (the running one abandoned) -> %s; run again "
                 "with --resume to finish\n",
                 SignalName(stopped), summary.episodes().size(), summary.planned(), summary.path().c_str());
    return StopSignal::ExitStatus(stopped);
  }
  return CheckExpectations(config, summary, opt.junit);
}

}  // namespace sd
