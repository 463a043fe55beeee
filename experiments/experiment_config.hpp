// ExperimentConfig: one study's whole configuration, assembled from a YAML file. Each
// folder owns its struct and defaults (EnvConfig, TrafficConfig, VehicleParams,
// AutopilotConfig, ...); this file maps YAML keys onto them and rejects any key no part read.
// Relative paths resolve against the config file's folder, as SUMO does.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/route_check.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"
#include "rl/ppo_config.hpp"

namespace sd {

class YamlReader;

// Where the routes come from: a split of the town's routes.yaml, listed ids, another
// routes file, or random routes planned by SUMO's router.
struct RouteSource {
  std::string split = "test";                                // train | test | all
  std::vector<std::string> ids;                              // explicit route ids (override split)
  std::string file;                                          // routes.yaml path ("" = next to the network)
  int random_count = 0;                                      // > 0: plan this many random routes instead
  double random_min_length = 300, random_max_length = 1500;  // m
  int random_seed = 0;
  int limit = -1;  // keep at most this many routes (-1 all)
  // `scenario.allow_turnarounds`: routes may use turnaround links whose turning circle the ego
  // fits (core/route_check.hpp); off: no U-turns at all.
  bool allow_turnarounds = false;
};

struct ExpectBound {
  std::string metric;  // driving_score | route_completion | infraction_score; per episode also
                       // collisions or an infraction key (counts)
  bool has_min = false, has_max = false;
  double min = 0, max = 1;
};

// How `sumodrive train` evaluates its policy between updates (leaderboard scoring, the
// config's traffic) to keep the best checkpoint: routes of the town other than the test split.
struct TrainEvalConfig {
  std::string split = "train";  // train | test | all (of the town's routes.yaml)
  int limit = 4;                // routes
  std::vector<int> seeds = {0};
};

struct ExperimentConfig {
  std::string file;     // the YAML file
  std::string name;     // config name (file stem unless `name:` is given)
  std::string network;  // resolved .net.xml path
  RouteSource routes;
  EnvConfig env;
  // The observation sources the file names (env.observation.sources also holds the defaults):
  // with --agent ppo:CKPT these replace the checkpoint's sources where the shapes agree.
  std::map<ChannelKey, SourceKind> observation_given;
  AutopilotConfig autopilot;
  std::vector<int> seeds = {0};
  std::vector<ExpectBound> expect;          // `expect:` bounds on the batch's means
  std::vector<ExpectBound> expect_episode;  // `expect.episode:` bounds every episode must meet
  PpoConfig ppo;                            // `ppo:` (sumodrive train)
  TrainEvalConfig train_eval;               // `ppo.eval:`
  std::string device = "cpu";               // `ppo.device`: cpu | cuda
  // `ppo.towns`: the training workers' nets (resolved .net.xml paths); worker i drives
  // towns[i mod N], as ROACH gives each env its own town. Empty: every worker drives `network`.
  std::vector<std::string> train_towns;
  // What network_fixes patched (experiments/network_fixes.hpp): the net as given (network then
  // names the patched copy) and one line per change; empty when the net needed none.
  struct NetworkFixes {
    std::string original;
    std::vector<std::string> changes;
  } network_fixes;
  // Random routes the route check skipped (filled by the batch's PlanRoutes; for the summary).
  RouteCheckTally route_check;
  std::string sumocfg;  // `scenario.sumocfg` (resolved path; "" = none): the background's scenario
};

// Folder of the bundled towns (networks/ of the source tree, or $SUMODRIVE_NETWORKS).
std::string NetworksDir();
// A bundled town name or a path (relative to `base_dir`) -> the .net.xml path.
std::string ResolveNetwork(const std::string& value, const std::string& base_dir, const std::string& config_file);

ExperimentConfig LoadExperimentConfig(const std::string& file);
// ConfigError naming `file` and `key` unless `v` is finite and in [lo, hi] ((lo, hi] when
// `open_lo`); the message gives the range with its `unit` (SI).
void CheckRange(const std::string& file, const std::string& key, double v, double lo, double hi, const char* unit,
                bool open_lo = false);
// ConfigError naming `file` (or a flag) and `key` unless `seeds` has at least one seed and
// none twice (a repeated seed would silently run once).
void CheckSeeds(const std::string& file, const std::string& key, const std::vector<int>& seeds);
// The same from an open reader, without rejecting unread keys: for commands whose config has
// sections of their own (e.g. `collect:`), which read those and then call y.RejectUnused().
ExperimentConfig ReadExperimentConfig(YamlReader& y);

// `key: [min, max]` of integers >= 0 (left as is when absent).
void ReadRange(YamlReader& y, const std::string& key, std::array<int, 2>& range);
// A triangular-perturbation section (`autopilot.perturbation`, `collect.perturbation`):
// enabled, probability, steer_share, steer: [min, max], acc: [min, max], duration: [min, max], cooldown.
void ReadPerturbation(YamlReader& y, const std::string& section, PerturbationConfig& p);

}  // namespace sd
