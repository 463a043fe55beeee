// DdppoRank: what `sumodrive train` under `mpirun -np N` changes in a rank's TrainerSetup for
// DD-PPO (rl/gradient_sync.hpp, rl/ppo_trainer.hpp). Every rank runs its own ppo.n_envs env
// workers and learner replica with the MPI gradient sync. Rank 0 alone owns --out: it writes
// the logs, plots and checkpoints and runs the evaluation. With --resume rank 0 sends its
// last.pt to the others, so every rank starts from the same parameters, optimiser state and
// counters whatever N the checkpoint was written with. Ranks r > 0 train in a private temp
// folder (removed at the end) that nothing reads. The checkpoint's meta records the ranks
// and each rank's seed ("ddppo": {"ranks", "rank_seeds"}).
#pragma once

#include <string>

#include "experiments/mpi_gradient_sync.hpp"
#include "experiments/mpi_world.hpp"
#include "rl/ppo_trainer.hpp"

namespace sd {

class DdppoRank {
 public:
  // Adapts `setup` (kept by pointer: it gets this object's sync) for this rank.
  DdppoRank(MpiWorld& world, TrainerSetup* setup);
  ~DdppoRank();
  DdppoRank(const DdppoRank&) = delete;
  DdppoRank& operator=(const DdppoRank&) = delete;

  // Rank 0: one stderr line with the gradient all-reduce count, size and mean time.
  void Report() const;

 private:
  MpiWorld& world_;
  MpiGradientSync sync_;
  std::string private_dir_;  // ranks > 0
};

}  // namespace sd
