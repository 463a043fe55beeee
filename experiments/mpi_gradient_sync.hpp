// MpiGradientSync: DD-PPO's reductions (rl/gradient_sync.hpp) over the ranks of an MPI job
// (experiments/mpi_world.hpp). `sumodrive train` under `mpirun -np N` hands it to the trainer;
// a one-process train keeps the trainer's null sync.
#pragma once

#include <cstdint>
#include <span>

#include "experiments/mpi_world.hpp"
#include "rl/gradient_sync.hpp"

namespace sd {

class MpiGradientSync final : public GradientSync {
 public:
  explicit MpiGradientSync(MpiWorld& world) : world_(world) {}
  int rank() const override { return world_.rank(); }
  int ranks() const override { return world_.size(); }
  void AllReduceSum(std::span<float> values) override;
  void AllReduceSum(std::span<double> values) override;
  double MinOverRanks(double value) override;
  // RuntimeFailure listing every rank's hash when they differ.
  void CheckSame(std::uint64_t hash) override;

  long reductions() const { return reductions_; }     // gradient all-reduces so far
  double reduce_seconds() const { return seconds_; }  // wall time spent in them
  std::size_t floats() const { return floats_; }      // of the last one

 private:
  MpiWorld& world_;
  long reductions_ = 0;
  double seconds_ = 0;
  std::size_t floats_ = 0;
};

}  // namespace sd
