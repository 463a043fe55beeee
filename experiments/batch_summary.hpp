// BatchSummary: what a `sumodrive batch` run has finished, kept on disk as it goes:
// OUT/summary.json and OUT/summary.md (rewritten atomically after each episode; the schema is in
// DESIGN.md) and OUT/running.json, which names the episode being run. --resume reads both back:
// the episodes already recorded, and the one that was running when the process died, recorded
// as crashed (score 0) so that the batch moves past it. A folder made with another config,
// agent or program version is refused (RunFingerprint).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/episode_runner.hpp"
#include "experiments/experiment_config.hpp"

namespace sd {

class BatchSummary {
 public:
  // A batch of `planned` episodes of `config` (kept by reference) driven by `agent` (its
  // --agent spec), recorded in the folder `out_dir`. The run's git revision and start time
  // are taken now.
  BatchSummary(const ExperimentConfig& config, std::string agent, const std::string& out_dir, int planned);

  // Reads back OUT/summary.json (ConfigError naming it when it cannot be read) and then
  // OUT/running.json (an unreadable marker is ignored); either may be absent.
  void Resume();

  bool Finished(const std::string& route, int seed) const;
  // Writes OUT/running.json naming the episode about to run.
  void MarkRunning(const std::string& route, int seed) const;
  void Add(const EpisodeResult& episode) { done_.push_back(episode); }
  // Rewrites OUT/summary.json and OUT/summary.md from the episodes so far.
  void Write() const;
  // Removes OUT/running.json: no episode is running any more.
  void ClearRunning() const;

  // Mean and std over seeds of each metric, infraction counts and the episode count.
  nlohmann::json Aggregate() const;
  const std::vector<EpisodeResult>& episodes() const { return done_; }
  int planned() const { return planned_; }
  const std::string& path() const { return summary_path_; }  // OUT/summary.json

 private:
  void ReadSummary();
  void RefuseAnotherRun(const nlohmann::json& old) const;
  void RecordCrashedEpisode();

  const ExperimentConfig& config_;
  const std::string agent_, out_, summary_path_, running_path_;
  const int planned_;
  nlohmann::json run_;                // {"git": ..., "started": ...}, of the first invocation when resumed
  const nlohmann::json fingerprint_;  // RunFingerprint of this invocation
  std::vector<EpisodeResult> done_;
};

}  // namespace sd
