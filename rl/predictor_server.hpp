// PredictorServer: the learner's side of batched predictors. Loads the BEV, route and stop
// models that the env config's predicted sources need, once (perception/batched_predictors.hpp),
// sizes the env workers' predictor areas (rl/env_worker.hpp) and, when the workers of a tick
// have posted their requests, runs each model once over all of them and writes the outputs
// back. The workers keep every per-env state (localiser, history, targets) and compose their
// observations as before; only the models' forward passes move here.
#pragma once

#include <memory>
#include <vector>

#include "perception/batched_predictors.hpp"
#include "rl/driving_env.hpp"
#include "rl/env_worker.hpp"

namespace sd {

// The models the predicted sources of `observation` need.
PredictorUse PredictorsUsed(const ObservationConfig& observation);

class PredictorServer {
 public:
  // ConfigError as for one env (cameras off, a missing or mismatched checkpoint).
  explicit PredictorServer(const EnvConfig& config);

  const PredictorArea& area() const { return area_; }
  // Runs the posted requests: per worker its slot and its predictor area (slot.want_* say what).
  void Serve(const std::vector<WorkerSlot*>& slots, const std::vector<std::uint8_t*>& areas);
  // Counters since construction: forward passes run and the requests they answered.
  long passes() const { return passes_; }
  long requests() const { return requests_; }

 private:
  BatchedPredictors models_;
  PredictorArea area_;
  long passes_ = 0, requests_ = 0;
};

// A server when `config` has a predicted source, else null (the workers need none).
std::shared_ptr<PredictorServer> MakePredictorServer(const EnvConfig& config);

}  // namespace sd
