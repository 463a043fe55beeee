// `sumodrive batch`: every route x seed of a config, evaluated with the leaderboard's
// terminations. Bad input (config, agent, network, routes, --out, too many episodes) exits 2
// before the --out folder is made or any episode runs. The folder is locked for the run
// (RunLock). Each episode runs in a worker process (EpisodeProcess), so SUMO dying by a signal
// costs that episode only: it is recorded `crashed` (DS 0, IS 0) and the batch goes on. Each
// result is appended to OUT/episodes.jsonl as soon as it ends and the summaries are rebuilt
// from it (BatchSummary); --resume skips what the folder holds. SIGINT / SIGTERM abandon the
// running episode, write the summaries and return 130 / 143; --resume runs that episode again.
// Returns the exit status (0, or 1 when an `expect:` bound is missed).
// Under `mpirun -np N` (experiments/mpi_world.hpp) the episodes still to run are dealt to the
// ranks in rounds (the j-th of them to rank j % N); rank 0 alone locks and reads the folder,
// and after each round records the round's results in the single-process order, so the
// summary equals a one-process run's (timing fields aside) and --resume works with any N. A
// rank that dies (kill -9) ends the job (mpirun's rule): what the record holds stays valid and
// --resume runs the rest, each episode once. Every rank returns rank 0's status.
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
  int max_episodes = 10000;  // routes x seeds above this exit 2
  std::string junit;         // "" = none; else a JUnit XML report written here at the end
};

int RunBatch(const BatchOptions& options);

}  // namespace sd
