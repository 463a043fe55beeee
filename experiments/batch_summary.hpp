// BatchSummary: what a `sumodrive batch` run has finished, kept on disk as it goes.
// OUT/episodes.jsonl (EpisodeLog) is the record: a header with the run's fingerprint, then one
// line per finished episode, appended and fsynced as it ends. OUT/summary.json and
// OUT/summary.md (schema in DESIGN.md) are rebuilt from the episodes atomically: at the start,
// every few seconds while episodes end (WriteIfDue) and at the end, so recording an episode
// costs the same at the 10,000th as at the first. --resume reads the record back (a folder
// written before episodes.jsonl existed: summary.json) and skips what it holds; a folder made
// with another config, agent or program version is refused (RunFingerprint). A crashed
// episode (its process died by a signal) is a finished episode scored 0; an interrupted one
// is not recorded, so --resume runs it again.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "experiments/episode_log.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/experiment_config.hpp"

namespace sd {

class BatchSummary {
 public:
  // A batch of `planned` episodes of `config` (kept by reference) driven by `agent` (its
  // --agent spec), recorded in the folder `out_dir`. The run's git revision and start time
  // are taken now.
  BatchSummary(const ExperimentConfig& config, std::string agent, const std::string& out_dir, int planned);

  // Starts the record: with `resume`, reads back what the folder holds first (ConfigError
  // naming the file when it cannot be read or belongs to another run); then rewrites
  // OUT/episodes.jsonl with those episodes (dropping a torn last line) and the summaries.
  void Start(bool resume);

  bool Finished(const std::string& route, int seed) const { return keys_.count({route, seed}) > 0; }
  // Records a finished (or crashed) episode: appended to OUT/episodes.jsonl at once.
  void Add(const EpisodeResult& episode);
  // Rewrites OUT/summary.json and OUT/summary.md from the episodes so far.
  void Write();
  // Write() when the last one is `every` old or more, and at least 20x its own duration ago.
  void WriteIfDue(std::chrono::seconds every = std::chrono::seconds(5));

  // Mean and std over seeds of each metric, infraction counts and the episode count.
  nlohmann::json Aggregate() const;
  const std::vector<EpisodeResult>& episodes() const { return done_; }
  int planned() const { return planned_; }
  const std::string& path() const { return summary_path_; }  // OUT/summary.json

 private:
  void Resume();
  void ReadLegacySummary(const nlohmann::json& old);
  void RefuseAnotherRun(const nlohmann::json& fingerprint, const nlohmann::json& old, const std::string& file) const;
  void Remember(const EpisodeResult& e);

  const ExperimentConfig& config_;
  const std::string agent_, out_, summary_path_;
  const int planned_;
  nlohmann::json run_;                // {"git": ..., "started": ...}, of the first invocation when resumed
  const nlohmann::json fingerprint_;  // RunFingerprint of this invocation
  EpisodeLog log_;
  std::vector<EpisodeResult> done_;
  std::set<std::pair<std::string, int>> keys_;        // (route, seed) of done_
  std::chrono::steady_clock::time_point written_{};   // when Write() last ended
  std::chrono::steady_clock::duration write_time_{};  // how long it took
};

}  // namespace sd
