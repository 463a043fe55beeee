// GradientSync: how the learner replicas of a DD-PPO run (Wijmans et al. 2020: decentralised,
// synchronous, gradients all-reduced) agree, so that every rank takes the same optimiser step
// from its own rollout. PpoUpdate calls it after each backward pass (the flattened gradients,
// averaged before the gradient-norm clipping), for the advantage normalisation of each
// minibatch (sums of n, sum and sum of squares over the ranks' minibatches, so the mean and
// unbiased std are those of the union), for the KL early stop (the epoch's KL over every
// rank's minibatches) and for the update's statistics; after the update it checks the
// parameter hash equal on every rank. The base class is the single process (rank 0 of 1, every
// reduction the identity); experiments/ implements it with MPI (rl/ never sees MPI).
#pragma once

#include <cstdint>
#include <span>

#include "rl/policy_network.hpp"

namespace sd {

class GradientSync {
 public:
  virtual ~GradientSync() = default;
  virtual int rank() const { return 0; }
  virtual int ranks() const { return 1; }
  // Element-wise sums over the ranks, in place.
  virtual void AllReduceSum(std::span<float> values) {}
  virtual void AllReduceSum(std::span<double> values) {}
  // The smallest `value` of any rank, on every rank.
  virtual double MinOverRanks(double value) { return value; }
  // Throws RuntimeFailure naming the ranks when `hash` differs between ranks.
  virtual void CheckSame(std::uint64_t hash) {}
};

// Each parameter's gradient replaced by its mean over the ranks (one reduction of all of
// them, flattened). Nothing in a single process.
void AverageGradients(GradientSync& sync, RoachPolicy& policy);
// FNV-1a of every parameter's bytes, in order: equal exactly when the parameters are.
std::uint64_t ParameterHash(RoachPolicy& policy);
// A rank's seed from the run's: `seed` itself on rank 0 (a one-process run is unchanged).
std::uint64_t RankSeed(std::uint64_t seed, int rank);

}  // namespace sd
