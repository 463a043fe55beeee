// PredictorRunner: where a PerceptionStack's learned models run. The stack decides what to
// predict and keeps every per-env state (localiser, history, targets); a runner only turns
// model inputs into model outputs. The stack's default runs its own models at batch 1 in this
// process; an env worker's runner (rl/env_worker.cpp) ships the inputs through its
// shared-memory slot to the learner, which runs the requests of all workers as one batch
// (perception/batched_predictors.hpp). Both give the same outputs for the same inputs.
#pragma once

#include <cstdint>

#include "render/camera/camera_images.hpp"

namespace sd {

class PredictorRunner {
 public:
  virtual ~PredictorRunner() = default;
  // The camera models on one frame of the env's rig: the BEV model into `bev_planes` (classes
  // x BEV plane, 255 present / 0) when it is not null, the stop model's probability of "affected
  // by a red light" into `*stop_p` when it is not null.
  virtual void RunCameraModels(const CameraImages& cams, std::uint8_t* bev_planes, float* stop_p) = 0;
  // The route model: road and lane planes (192 x 192, > 0 present) and the next 5 targets (5 x
  // 2 floats, m, ego frame x forward, y left) -> `route` (192 x 192, 255 / 0).
  virtual void RunRoute(const std::uint8_t* road, const std::uint8_t* lane, const float* targets,
                        std::uint8_t* route) = 0;
};

}  // namespace sd
