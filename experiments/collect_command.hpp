// `sumodrive collect`: builds the driving dataset (rl/dataset_collector) from a config whose
// `collect:` section names the towns, traffic ranges, weather presets, perturbation, split and
// compression (keys in experiments/configs/README.md), the rest being the usual experiment
// keys (routes, traffic, cameras, weather, autopilot, sensors). Size in frames or hours of
// driving; --resume continues an interrupted collection. SIGINT / SIGTERM abandon the running
// episode and return 130 / 143 (the finished episodes stay indexed). Returns the exit status.
#pragma once

#include <cstdint>
#include <string>

#include "rl/dataset_collector.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

struct CollectCommandOptions {
  std::string config_file;  // "" = experiments/configs/collect.yaml
  std::string out_dir;
  std::int64_t frames = 0;          // 0 = from --hours or the config's collect.frames
  double hours = 0;                 // hours of driving (x 3600 / dt frames)
  int seed = -1;                    // -1 = the config's collect.seed
  std::string agent = "autopilot";  // who drives: the perturbed autopilot, or ppo:CHECKPOINT
  bool resume = false;
  bool quiet = false;
};

// Reads the collect config (ConfigError naming file and key on bad input). `agent` as batch's
// --agent: `ppo:CHECKPOINT` drives with the policy (unperturbed) on its own BEV geometry, and
// the dataset's BEV then has that geometry; its spec is part of the config hash (--resume).
CollectConfig LoadCollectConfig(const std::string& file, std::int64_t* default_frames,
                                const std::string& agent = "autopilot");
int RunCollect(const CollectCommandOptions& options);
// Adds `collect` to `app`. When the command line names it, it runs after parsing and stores its
// exit status in *exit_status.
void AddCollectCommand(CLI::App& app, int* exit_status);
// The default config file (experiments/configs/collect.yaml of the source tree).
std::string DefaultCollectConfig();

}  // namespace sd
