#include "experiments/batch_summary.hpp"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/config_error.hpp"
#include "core/metrics.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/run_fingerprint.hpp"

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

const char* kMetrics[] = {"driving_score", "route_completion", "infraction_score"};

double Metric(const EpisodeResult& r, const std::string& m) {
  if (m == "driving_score") return r.score.driving_score;
  if (m == "route_completion") return r.score.route_completion;
  return r.score.infraction_score;
}

json AggregateEpisodes(const std::vector<EpisodeResult>& eps, json* per_seed) {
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

BatchSummary::BatchSummary(const ExperimentConfig& config, std::string agent, const std::string& out_dir, int planned)
    : config_(config),
      agent_(std::move(agent)),
      out_(out_dir),
      summary_path_((fs::path(out_dir) / "summary.json").string()),
      running_path_((fs::path(out_dir) / "running.json").string()),
      planned_(planned),
      run_({{"git", GitRevision()}, {"started", NowIso()}}),
      fingerprint_(RunFingerprint(config, agent_)) {}

void BatchSummary::Resume() {
  if (fs::exists(summary_path_)) ReadSummary();
  // An episode that was running when the process died (SUMO can abort) is recorded as
  // crashed, so --resume moves past it instead of crashing on it again.
  if (fs::exists(running_path_)) RecordCrashedEpisode();
}

void BatchSummary::ReadSummary() {
  std::ifstream in(summary_path_);
  json old;
  try {
    in >> old;
    RefuseAnotherRun(old);
    for (const json& e : old.at("episodes")) done_.push_back(EpisodeFromJson(e));
    if (old.contains("run")) run_ = old["run"];
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& ex) {
    throw ConfigError(summary_path_, "episodes", std::string("cannot resume: ") + ex.what(),
                      "delete the file or run without --resume");
  }
}

// The folder's episodes must come from this run's config, agent and version (summaries
// written before the fingerprint existed are checked by config name and agent).
void BatchSummary::RefuseAnotherRun(const json& old) const {
  std::string diff;
  if (old.contains("fingerprint")) {
    diff = FingerprintDifference(old["fingerprint"], fingerprint_);
  } else if (old.value("config", "") != config_.name || old.value("agent", "") != agent_) {
    diff = "config or agent ('" + old.value("config", "") + "', '" + old.value("agent", "") + "' in the folder)";
  }
  if (!diff.empty())
    throw ConfigError(summary_path_, "fingerprint", "cannot resume: the folder holds a run made with another " + diff,
                      "resume with the same config and agent, or give another --out");
}

void BatchSummary::RecordCrashedEpisode() {
  std::ifstream in(running_path_);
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
    for (const auto& e : done_) known = known || (e.route == crashed.route && e.seed == crashed.seed);
    if (!known) {
      done_.push_back(crashed);
      std::fprintf(stderr, "resume: %s seed %d was running when the last batch died; recorded as crashed\n",
                   crashed.route.c_str(), crashed.seed);
    }
  } catch (const std::exception&) {
    // An unreadable marker only means no episode was recorded as crashed.
  }
}

bool BatchSummary::Finished(const std::string& route, int seed) const {
  for (const auto& e : done_)
    if (e.route == route && e.seed == seed) return true;
  return false;
}

void BatchSummary::MarkRunning(const std::string& route, int seed) const {
  WriteFileAtomic(running_path_, json{{"route", route}, {"seed", seed}}.dump() + "\n");
}

void BatchSummary::Write() const {
  json per_seed;
  json summary = {{"config", config_.name},
                  {"config_file", fs::absolute(config_.file).string()},
                  {"network", config_.network},
                  {"agent", agent_},
                  {"run", run_},
                  {"fingerprint", fingerprint_},
                  {"planned_episodes", planned_},
                  {"episodes", json::array()}};
  for (const auto& e : done_) summary["episodes"].push_back(EpisodeToJson(e));
  summary["aggregate"] = AggregateEpisodes(done_, &per_seed);
  summary["per_seed"] = per_seed;
  WriteFileAtomic(summary_path_, summary.dump(2) + "\n");
  WriteFileAtomic((fs::path(out_) / "summary.md").string(), Markdown(summary));
}

void BatchSummary::ClearRunning() const { fs::remove(running_path_); }

json BatchSummary::Aggregate() const {
  json per_seed;
  return AggregateEpisodes(done_, &per_seed);
}

}  // namespace sd
