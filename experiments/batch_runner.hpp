// `sumodrive batch`: every route x seed of a config, evaluated with the leaderboard's
// terminations. Each episode's result is recorded as soon as it ends (summary.json and
// summary.md rewritten atomically); --resume skips the episodes already recorded, so a
// crash loses at most the running episode. Returns the exit status (0, or 1 when an
// `expect:` bound is missed).
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"

namespace sd {

struct BatchOptions {
  std::string config_file;
  std::string out_dir;     // "" = runs/<config name>
  std::vector<int> seeds;  // empty = the config's
  std::string agent = "autopilot";
  bool resume = false;
  bool quiet = false;
};

int RunBatch(const BatchOptions& options);

}  // namespace sd
