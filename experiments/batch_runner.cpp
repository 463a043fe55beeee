#include "experiments/batch_runner.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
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
#include "experiments/mpi_world.hpp"
#include "experiments/network_fixes.hpp"
#include "experiments/route_set.hpp"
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

// One episode still to run: its route's index, its seed and its place k (1-based) among all
// route x seed of the batch, seed by seed.
struct PlannedEpisode {
  int route = 0, seed = 0, k = 0;
};

// Every route x seed not yet in `summary`, seed by seed.
std::vector<PlannedEpisode> Pending(const std::vector<Route>& routes, const std::vector<int>& seeds,
                                    const BatchSummary& summary) {
  std::vector<PlannedEpisode> plan;
  int k = 0;
  for (int seed : seeds)
    for (std::size_t i = 0; i < routes.size(); ++i)
      if (++k, !summary.Finished(routes[i].name, seed)) plan.push_back({static_cast<int>(i), seed, k});
  return plan;
}

// Rank 0's plan on every rank (an MPI job: rank 0 alone reads the folder).
std::vector<PlannedEpisode> SharedPlan(const std::vector<PlannedEpisode>& plan, MpiWorld& world) {
  if (!world.distributed()) return plan;
  json j = json::array();
  for (const PlannedEpisode& p : plan) j.push_back({p.route, p.seed, p.k});
  std::vector<PlannedEpisode> out;
  for (const json& e : json::parse(world.Broadcast(j.dump()))) out.push_back({e[0], e[1], e[2]});
  return out;
}

// What one rank did in a round: ran `result`, was stopped by `signal`, or had nothing to run.
struct RankOutcome {
  bool ran = false;
  int signal = 0;
  EpisodeResult result;
};

// This rank's episode `p` of the plan, run in the worker process.
RankOutcome RunPlanned(EpisodeProcess& worker, const std::vector<Route>& routes, const PlannedEpisode& p) {
  RankOutcome out;
  if ((out.signal = StopSignal::received()) != 0) return out;
  const EpisodeOutcome o = worker.Run(p.route, p.seed);
  if (o.kind == EpisodeOutcome::Kind::Interrupted) {
    out.signal = o.signal;
    return out;
  }
  out.ran = true;
  out.result = Recorded(o, routes[static_cast<std::size_t>(p.route)].name, p.seed);
  return out;
}

// Every rank's outcome of a round, in rank order (the plan's order), on every rank.
std::vector<RankOutcome> Exchange(RankOutcome mine, MpiWorld& world) {
  if (!world.distributed()) return {std::move(mine)};
  const json j = mine.ran ? json{{"episode", EpisodeToJson(mine.result)}} : json{{"signal", mine.signal}};
  std::vector<RankOutcome> all;
  for (const std::string& s : world.AllGather(j.dump())) {
    const json e = json::parse(s);
    RankOutcome o;
    o.ran = e.contains("episode");
    if (o.ran) o.result = EpisodeFromJson(e["episode"]);
    o.signal = e.value("signal", 0);
    all.push_back(std::move(o));
  }
  return all;
}

// "batch: 4 episodes over 2 ranks (rank 0: 2, rank 1: 2)" (an MPI job's rank 0).
void PrintShares(const std::vector<int>& per_rank) {
  std::string shares;
  int total = 0;
  for (std::size_t r = 0; r < per_rank.size(); ++r) {
    shares += (r ? ", rank " : "rank ") + std::to_string(r) + ": " + std::to_string(per_rank[r]);
    total += per_rank[r];
  }
  std::fprintf(stderr, "batch: %d episodes over %zu ranks (%s)\n", total, per_rank.size(), shares.c_str());
}

// The plan's episodes dealt to the ranks in rounds (episode j of the plan runs on rank
// j % ranks), each in this rank's worker process; after each round rank 0 records the round's
// results in the plan's order (`summary`: null on the other ranks). Returns the signal that
// stopped the batch (on any rank), or 0.
int RunEpisodes(EpisodeProcess& worker, const std::vector<Route>& routes, const std::vector<PlannedEpisode>& plan,
                bool quiet, BatchSummary* summary, MpiWorld& world) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t ranks = static_cast<std::size_t>(world.size());
  int ran = 0;
  std::vector<int> per_rank(ranks, 0);
  for (std::size_t base = 0; base < plan.size(); base += ranks) {
    const std::size_t j = base + static_cast<std::size_t>(world.rank());
    const std::vector<RankOutcome> round =
        Exchange(j < plan.size() ? RunPlanned(worker, routes, plan[j]) : RankOutcome{}, world);
    int stopped = 0;
    for (std::size_t r = 0; r < round.size(); ++r) {
      if (!round[r].ran) {
        stopped = std::max(stopped, round[r].signal);
        continue;
      }
      const PlannedEpisode& p = plan[base + r];
      ++ran;
      ++per_rank[r];
      if (!summary) continue;
      const EpisodeResult& e = round[r].result;
      summary->Add(e);
      summary->WriteIfDue();
      if (e.crash_signal != 0) {
        PrintCrash(p.k, summary->planned(), e.route, p.seed, e);
      } else if (!quiet) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        PrintProgress(p.k, summary->planned(), e.route, p.seed, e, el / ran * (summary->planned() - p.k));
      }
    }
    if (stopped != 0) return stopped;
  }
  if (summary && world.distributed()) PrintShares(per_rank);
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

// Rank 0's end of the batch: the summaries written, the stop reported, the `expect:` check.
int Conclude(const ExperimentConfig& config, BatchSummary& summary, int stopped, const std::string& junit) {
  summary.Write();
  if (stopped != 0) {
    std::fprintf(stderr,
                 "batch: stopped by %s with %zu of %d episodes recorded (the running one abandoned) -> %s; run again "
                 "with --resume to finish\n",
                 SignalName(stopped), summary.episodes().size(), summary.planned(), summary.path().c_str());
    return StopSignal::ExitStatus(stopped);
  }
  return CheckExpectations(config, summary, junit);
}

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
  // In an MPI job (experiments/mpi_world.hpp) rank 0 alone owns the folder and the summary.
  MpiWorld& world = MpiWorld::Get();
  std::optional<RunLock> lock;
  std::optional<BatchSummary> summary;
  std::vector<PlannedEpisode> plan;
  if (world.root()) {
    const std::string out =
        PrepareOutFolder(opt.out_dir.empty() ? (fs::path("runs") / config.name).string() : opt.out_dir);
    lock.emplace(out);
    RecordNetworkFixes(config, out);  // the patched net beside the run, the changes on stderr
    ReportRouteSkips(config.route_check);
    summary.emplace(config, opt.agent, out, static_cast<int>(routes.size() * seeds.size()));
    summary->Start(opt.resume);
    plan = Pending(routes, seeds, *summary);
  }
  plan = SharedPlan(plan, world);
  const IgnoredSigpipe no_sigpipe;  // a worker that died makes writes to it fail, not kill us
  EpisodeProcess worker(WorkerArgv(opt, RunFingerprint(config, opt.agent)));
  int stopped = 0;
  try {
    stopped = RunEpisodes(worker, routes, plan, opt.quiet, summary ? &*summary : nullptr, world);
  } catch (...) {
    if (summary) summary->Write();  // what finished is kept; episodes.jsonl has it already
    throw;
  }
  const int status = summary ? Conclude(config, *summary, stopped, opt.junit) : 0;
  return std::stoi(world.Broadcast(std::to_string(status)));  // every rank exits as rank 0
}

}  // namespace sd
