#include "experiments/batch_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/config_error.hpp"
#include "core/metrics.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/network_fixes.hpp"
#include "experiments/run_fingerprint.hpp"

#ifndef SD_SOURCE_DIR
#define SD_SOURCE_DIR "."
#endif

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string GitRevision() {
  // --no-optional-locks: reading the revision never takes the source tree's index.lock.
  std::string cmd =
      std::string("git --no-optional-locks -C '") + SD_SOURCE_DIR + "' describe --always --dirty 2>/dev/null";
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

// The traffic-light metrics over the episodes that recorded them (core's SumReports: rates
// from the summed counts, overshoot over every stop at red, the classifier's precision,
// recall and F1 from its summed confusion counts, the background traffic's mean waiting time
// and time loss per vehicle (s) and vehicles per signalised junction and hour from the summed
// traffic counts); null when none did.
json AggregateSignals(const std::vector<EpisodeResult>& eps) {
  std::vector<SignalReport> reports;
  for (const auto& e : eps)
    if (!e.signals.is_null()) reports.push_back(SignalsFromJson(e.signals));
  if (reports.empty()) return nullptr;
  const SignalReport r = SumReports(reports);
  json a = {{"red_runs_per_km", r.red_runs_per_km},
            {"red_runs_per_signal", r.red_runs_per_signal},
            {"signals_passed", static_cast<double>(r.signals_passed)},
            {"overshoot_mean_m", r.overshoot_mean_m},
            {"overshoot_max_m", r.overshoot_max_m},
            {"stopped_at_red_s_per_episode", r.stopped_at_red_s / static_cast<double>(reports.size())},
            {"dilemma_events", static_cast<double>(r.dilemma_events)},
            {"dilemma_stopped", static_cast<double>(r.dilemma_stopped)},
            {"dilemma_cleared", static_cast<double>(r.dilemma_cleared)},
            {"dilemma_ran_red", static_cast<double>(r.dilemma_ran_red)}};
  if (r.traffic.ran) {  // SUMO's side: per background vehicle, and per signalised junction and hour
    a["traffic_waiting_s"] = r.traffic.mean_waiting_s();
    a["traffic_time_loss_s"] = r.traffic.mean_time_loss_s();
    a["traffic_junction_vehicles_per_h"] = r.traffic.passes_per_junction_hour();
  }
  if (r.classifier_ran) {
    a["classifier_precision"] = r.precision();
    a["classifier_recall"] = r.recall();
    a["classifier_f1"] = r.f1();
  }
  return a;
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
  const auto crashed =
      std::count_if(eps.begin(), eps.end(), [](const EpisodeResult& e) { return e.crash_signal != 0; });
  if (crashed > 0) agg["crashed"] = crashed;  // scored 0 in every mean above
  json signals = AggregateSignals(eps);
  if (!signals.is_null()) agg["signals"] = signals;
  return agg;
}

// The crashed episodes, each with its signal and the last stderr lines of its process ("" when none).
std::string CrashedMarkdown(const json& episodes) {
  std::ostringstream md;
  for (const json& e : episodes) {
    if (!e.contains("crash")) continue;
    if (md.tellp() == 0)
      md << "\n## Crashed episodes\n\nThe process running them died by a signal (e.g. SUMO aborted); "
            "each scores DS 0, RC 0, IS 0 in the means above.\n";
    md << "\n### " << e["route"].get<std::string>() << " seed " << e["seed"].get<int>() << ": "
       << e["crash"]["signal"].get<std::string>() << "\n\n```\n";
    for (const json& l : e["crash"]["last_stderr"]) md << l.get<std::string>() << "\n";
    md << "```\n";
  }
  return md.str();
}

// The traffic-light metrics of the aggregate, one line each ("" when none were recorded).
std::string SignalsMarkdown(const json& aggregate) {
  if (!aggregate.contains("signals")) return "";
  std::ostringstream md;
  md << "\n| traffic lights | value |\n|---|---|\n";
  for (const auto& [k, v] : aggregate["signals"].items()) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "| %s | %.4g |\n", k.c_str(), v.get<double>());
    md << buf;
  }
  return md.str();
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
  md << SignalsMarkdown(a);
  md << "\n| route | seed | DS | RC | IS | end | infractions | sim s |\n|---|---|---|---|---|---|---|---|\n";
  for (const json& e : summary["episodes"]) {
    if (e.contains("crash")) continue;  // listed apart below
    std::string inf;
    for (const auto& [k, n] : e["infractions"].items())
      if (n.get<int>() > 0) inf += (inf.empty() ? "" : ", ") + k + " " + std::to_string(n.get<int>());
    std::snprintf(buf, sizeof(buf), "| %s | %d | %.3f | %.3f | %.3f | %s | %s | %.1f |\n",
                  e["route"].get<std::string>().c_str(), e["seed"].get<int>(), e["driving_score"].get<double>(),
                  e["route_completion"].get<double>(), e["infraction_score"].get<double>(),
                  e["end"].get<std::string>().c_str(), inf.empty() ? "-" : inf.c_str(), e["sim_seconds"].get<double>());
    md << buf;
  }
  md << CrashedMarkdown(summary["episodes"]);
  return md.str();
}

}  // namespace

BatchSummary::BatchSummary(const ExperimentConfig& config, std::string agent, const std::string& out_dir, int planned)
    : config_(config),
      agent_(std::move(agent)),
      out_(out_dir),
      summary_path_((fs::path(out_dir) / "summary.json").string()),
      planned_(planned),
      run_({{"git", GitRevision()}, {"started", NowIso()}}),
      fingerprint_(RunFingerprint(config, agent_)),
      log_((fs::path(out_dir) / "episodes.jsonl").string()) {}

void BatchSummary::Start(bool resume) {
  if (resume) Resume();
  fs::remove(fs::path(out_) / "running.json");  // the crash marker of earlier versions
  std::vector<json> lines;
  lines.reserve(done_.size());
  for (const auto& e : done_) lines.push_back(EpisodeToJson(e));
  log_.Start({{"fingerprint", fingerprint_}, {"run", run_}}, lines);
  Write();
}

void BatchSummary::Resume() {
  json old;
  if (fs::exists(summary_path_)) {
    std::ifstream in(summary_path_);
    try {
      in >> old;
    } catch (const std::exception& ex) {
      throw ConfigError(summary_path_, "episodes", std::string("cannot resume: ") + ex.what(),
                        "delete the file or run without --resume");
    }
    RefuseAnotherRun(old.value("fingerprint", json()), old, summary_path_);
  }
  if (!fs::exists(log_.path())) return ReadLegacySummary(old);
  const EpisodeLogContents c = EpisodeLog::Read(log_.path());
  RefuseAnotherRun(c.header.value("fingerprint", json()), json::object(), log_.path());
  if (c.header.contains("run")) run_ = c.header["run"];
  try {
    for (const json& e : c.episodes) Remember(EpisodeFromJson(e));
  } catch (const std::exception& ex) {
    throw ConfigError(log_.path(), "episodes", std::string("cannot resume: ") + ex.what(),
                      "delete the folder or run without --resume");
  }
  if (c.torn_tail) std::fprintf(stderr, "resume: ignored a torn last line of %s\n", log_.path().c_str());
}

// A folder written before episodes.jsonl existed: the episodes of its summary.json.
void BatchSummary::ReadLegacySummary(const json& old) {
  if (old.is_null()) return;
  try {
    for (const json& e : old.at("episodes")) Remember(EpisodeFromJson(e));
    if (old.contains("run")) run_ = old["run"];
  } catch (const std::exception& ex) {
    throw ConfigError(summary_path_, "episodes", std::string("cannot resume: ") + ex.what(),
                      "delete the file or run without --resume");
  }
}

// The folder's episodes must come from this run's config, agent and version (summaries
// written before the fingerprint existed are checked by config name and agent).
void BatchSummary::RefuseAnotherRun(const json& fingerprint, const json& old, const std::string& file) const {
  std::string diff;
  if (!fingerprint.is_null()) {
    diff = FingerprintDifference(fingerprint, fingerprint_);
  } else if (old.value("config", "") != config_.name || old.value("agent", "") != agent_) {
    diff = "config or agent ('" + old.value("config", "") + "', '" + old.value("agent", "") + "' in the folder)";
  }
  if (!diff.empty())
    throw ConfigError(file, "fingerprint", "cannot resume: the folder holds a run made with another " + diff,
                      "resume with the same config and agent, or give another --out");
}

void BatchSummary::Remember(const EpisodeResult& e) {
  if (!keys_.insert({e.route, e.seed}).second) return;  // recorded twice: keep the first
  done_.push_back(e);
}

void BatchSummary::Add(const EpisodeResult& episode) {
  Remember(episode);
  log_.Append(EpisodeToJson(episode));
}

void BatchSummary::WriteIfDue(std::chrono::seconds every) {
  // At least 20x the last write's own time apart, so rebuilding the summaries of a long run
  // never takes more than 5% of it.
  const auto due = std::max<std::chrono::steady_clock::duration>(every, 20 * write_time_);
  if (std::chrono::steady_clock::now() - written_ >= due) Write();
}

void BatchSummary::Write() {
  const auto t0 = std::chrono::steady_clock::now();
  json per_seed;
  json summary = {{"config", config_.name},
                  {"config_file", fs::absolute(config_.file).string()},
                  {"network", config_.network},
                  {"agent", agent_},
                  {"run", run_},
                  {"fingerprint", fingerprint_},
                  {"planned_episodes", planned_},
                  {"episodes", json::array()}};
  if (!config_.network_fixes.changes.empty()) summary["network_fixes"] = NetworkFixesJson(config_, out_);
  if (config_.routes.random_count > 0)
    summary["route_check"] = {{"checked", config_.route_check.checked},
                              {"skipped", config_.route_check.total()},
                              {"skipped_by_kind", config_.route_check.skipped},
                              {"examples", config_.route_check.examples}};
  for (const auto& e : done_) summary["episodes"].push_back(EpisodeToJson(e));
  summary["aggregate"] = AggregateEpisodes(done_, &per_seed);
  summary["per_seed"] = per_seed;
  WriteFileAtomic(summary_path_, summary.dump(2) + "\n");
  WriteFileAtomic((fs::path(out_) / "summary.md").string(), Markdown(summary));
  written_ = std::chrono::steady_clock::now();
  write_time_ = written_ - t0;
}

json BatchSummary::Aggregate() const {
  json per_seed;
  return AggregateEpisodes(done_, &per_seed);
}

}  // namespace sd
