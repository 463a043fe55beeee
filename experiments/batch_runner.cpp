#include "experiments/batch_runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/config_error.hpp"
#include "experiments/agent_factory.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/route_set.hpp"
#include "sumo_bridge/sumo_sim.hpp"

#ifndef SD_SOURCE_DIR
#define SD_SOURCE_DIR "."
#endif

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string GitRevision() {
  std::string cmd = std::string("git -C '") + SD_SOURCE_DIR + "' describe --always --dirty 2>/dev/null";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "unknown";
  char buf[64] = {0};
  std::string out = std::fgets(buf, sizeof(buf), p) ? buf : "unknown";
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

std::string NowIso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string Duration(double s) {
  char buf[32];
  const int m = static_cast<int>(s / 60);
  std::snprintf(buf, sizeof(buf), "%dm%02ds", m, static_cast<int>(s) - 60 * m);
  return buf;
}

const char* kMetrics[] = {"driving_score", "route_completion", "infraction_score"};

double Metric(const EpisodeResult& r, const std::string& m) {
  if (m == "driving_score") return r.score.driving_score;
  if (m == "route_completion") return r.score.route_completion;
  return r.score.infraction_score;
}

json Aggregate(const std::vector<EpisodeResult>& eps, json* per_seed) {
  json agg = json::object();
  std::vector<int> groups;
  for (const auto& e : eps) groups.push_back(e.seed);
  for (const char* m : kMetrics) {
    std::vector<double> v;
    for (const auto& e : eps) v.push_back(Metric(e, m));
    const MeanStd ms = MeanOverAllStdOverGroups(v, groups);
    agg[m] = {{"mean", ms.mean}, {"std", ms.std}};
  }
  std::map<int, std::vector<const EpisodeResult*>> by_seed;
  for (const auto& e : eps) by_seed[e.seed].push_back(&e);
  *per_seed = json::array();
  for (const auto& [seed, list] : by_seed) {
    json s = {{"seed", seed}, {"episodes", list.size()}};
    for (const char* m : kMetrics) {
      double sum = 0;
      for (const auto* e : list) sum += Metric(*e, m);
      s[m] = sum / list.size();
    }
    per_seed->push_back(s);
  }
  std::map<std::string, int> infractions;
  for (const auto& e : eps)
    for (const auto& [k, n] : e.score.infractions) infractions[k] += n;
  agg["infractions"] = infractions;
  agg["episodes"] = eps.size();
  return agg;
}

std::string Markdown(const json& summary) {
  std::ostringstream md;
  char buf[256];
  md << "# sumodrive batch: " << summary["config"].get<std::string>() << "\n\n";
  md << "- agent: " << summary["agent"].get<std::string>() << "\n- network: " << summary["network"].get<std::string>()
     << "\n- git: " << summary["run"]["git"].get<std::string>() << ", started "
     << summary["run"]["started"].get<std::string>() << "\n- episodes: " << summary["episodes"].size() << " of "
     << summary["planned_episodes"].get<int>() << "\n\n";
  const json& a = summary["aggregate"];
  md << "| metric | mean | std over seeds |\n|---|---|---|\n";
  for (const char* m : kMetrics) {
    std::snprintf(buf, sizeof(buf), "| %s | %.3f | %.3f |\n", m, a[m]["mean"].get<double>(), a[m]["std"].get<double>());
    md << buf;
  }
  md << "\n| route | seed | DS | RC | IS | end | infractions | sim s |\n|---|---|---|---|---|---|---|---|\n";
  for (const json& e : summary["episodes"]) {
    std::string inf;
    for (const auto& [k, n] : e["infractions"].items())
      if (n.get<int>() > 0) inf += (inf.empty() ? "" : ", ") + k + " " + std::to_string(n.get<int>());
    std::snprintf(buf, sizeof(buf), "| %s | %d | %.3f | %.3f | %.3f | %s | %s | %.1f |\n",
                  e["route"].get<std::string>().c_str(), e["seed"].get<int>(), e["driving_score"].get<double>(),
                  e["route_completion"].get<double>(), e["infraction_score"].get<double>(),
                  e["end"].get<std::string>().c_str(), inf.empty() ? "-" : inf.c_str(), e["sim_seconds"].get<double>());
    md << buf;
  }
  return md.str();
}

}  // namespace

int RunBatch(const BatchOptions& opt) {
  ExperimentConfig config = LoadExperimentConfig(opt.config_file);
  std::unique_ptr<Agent> agent = MakeAgent(opt.agent, config);
  const std::vector<int> seeds = opt.seeds.empty() ? config.seeds : opt.seeds;
  const std::string out = opt.out_dir.empty() ? (fs::path("runs") / config.name).string() : opt.out_dir;
  fs::create_directories(out);
  const std::string summary_path = (fs::path(out) / "summary.json").string();

  // Batch evaluation always uses the leaderboard's terminations.
  config.env.monitors = DefaultLeaderboardMonitors();
  DrivingEnv env(config.env);
  const std::vector<Route> routes = PlanRoutes(config, env.traffic());

  std::vector<EpisodeResult> done;
  json run = {{"git", GitRevision()}, {"started", NowIso()}};
  if (opt.resume && fs::exists(summary_path)) {
    std::ifstream in(summary_path);
    json old;
    try {
      in >> old;
      for (const json& e : old.at("episodes")) done.push_back(EpisodeFromJson(e));
      if (old.contains("run")) run = old["run"];
    } catch (const std::exception& ex) {
      throw ConfigError(summary_path, "episodes", std::string("cannot resume: ") + ex.what(),
                        "delete the file or run without --resume");
    }
  }
  // An episode that was running when the process died (SUMO can abort) is recorded as
  // crashed, so --resume moves past it instead of crashing on it again.
  const std::string running_path = (fs::path(out) / "running.json").string();
  if (opt.resume && fs::exists(running_path)) {
    std::ifstream in(running_path);
    json r;
    try {
      in >> r;
      EpisodeResult crashed;
      crashed.route = r.at("route").get<std::string>();
      crashed.seed = r.at("seed").get<int>();
      crashed.end = "crashed";
      crashed.score = ScoreRoute({}, 0.0, 0.0);
      crashed.raw_events = json::array();
      bool known = false;
      for (const auto& e : done) known = known || (e.route == crashed.route && e.seed == crashed.seed);
      if (!known) {
        done.push_back(crashed);
        std::fprintf(stderr, "resume: %s seed %d was running when the last batch died; recorded as crashed\n",
                     crashed.route.c_str(), crashed.seed);
      }
    } catch (const std::exception&) {
      // An unreadable marker only means no episode was recorded as crashed.
    }
  }
  auto finished = [&](const std::string& route, int seed) {
    for (const auto& e : done)
      if (e.route == route && e.seed == seed) return true;
    return false;
  };

  const int planned = static_cast<int>(routes.size() * seeds.size());
  auto write_summary = [&] {
    json per_seed;
    json summary = {{"config", config.name},
                    {"config_file", fs::absolute(config.file).string()},
                    {"network", config.network},
                    {"agent", opt.agent},
                    {"run", run},
                    {"planned_episodes", planned},
                    {"episodes", json::array()}};
    for (const auto& e : done) summary["episodes"].push_back(EpisodeToJson(e));
    summary["aggregate"] = Aggregate(done, &per_seed);
    summary["per_seed"] = per_seed;
    WriteFileAtomic(summary_path, summary.dump(2) + "\n");
    WriteFileAtomic((fs::path(out) / "summary.md").string(), Markdown(summary));
  };

  const auto t0 = std::chrono::steady_clock::now();
  int k = 0, ran = 0;
  for (int seed : seeds)
    for (const Route& route : routes) {
      ++k;
      if (finished(route.name, seed)) continue;
      WriteFileAtomic(running_path, json{{"route", route.name}, {"seed", seed}}.dump() + "\n");
      EpisodeResult r = RunEpisode(env, *agent, route, seed);
      done.push_back(r);
      ++ran;
      write_summary();
      if (!opt.quiet) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = el / ran * (planned - k);
        std::fprintf(stderr, "[%d/%d] %s seed %d: DS %.3f RC %.3f IS %.3f (%s) %ld steps, %.0f steps/s, ETA %s\n", k,
                     planned, route.name.c_str(), seed, r.score.driving_score, r.score.route_completion,
                     r.score.infraction_score, r.end.c_str(), r.steps, r.steps / std::max(1e-9, r.wall_seconds),
                     Duration(eta).c_str());
      }
    }
  write_summary();
  fs::remove(running_path);

  json per_seed;
  const json agg = Aggregate(done, &per_seed);
  std::fprintf(stderr, "mean DS %.3f  RC %.3f  IS %.3f over %zu episodes -> %s\n",
               agg["driving_score"]["mean"].get<double>(), agg["route_completion"]["mean"].get<double>(),
               agg["infraction_score"]["mean"].get<double>(), done.size(), summary_path.c_str());
  int status = 0;
  for (const ExpectBound& b : config.expect) {
    const double v = agg[b.metric]["mean"].get<double>();
    if ((b.has_min && v < b.min) || (b.has_max && v > b.max)) {
      std::fprintf(stderr, "expect: %s mean %.3f is outside [%s, %s]\n", b.metric.c_str(), v,
                   b.has_min ? std::to_string(b.min).c_str() : "-", b.has_max ? std::to_string(b.max).c_str() : "-");
      status = 1;
    }
  }
  return status;
}

}  // namespace sd
