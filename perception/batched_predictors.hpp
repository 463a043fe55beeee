// BatchedPredictors: the BEV, route and stop models of a configuration's predicted sources,
// loaded once and run on the requests of many envs together (one forward pass per model and
// call, in inference mode), for the learner that serves its env workers. The outputs are
// those of PerceptionStack's own batch-1 path for the same inputs: the same preprocessing,
// networks and thresholds. Geometry: the env's camera rig (native image size, RGB8) and the
// observation's BevSpec, checked at load as for one env (ConfigError naming observation.<key>).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "perception/perception_stack.hpp"
#include "render/bev/bev_spec.hpp"
#include "render/camera/camera_rig.hpp"

namespace sd {

// Which models the predicted sources of a config need.
struct PredictorUse {
  bool bev = false;    // road, lane, vehicles or pedestrians: predicted
  bool route = false;  // route: predicted
  bool stop = false;   // stop_zone: predicted_binary
  bool any() const { return bev || route || stop; }
};

class BatchedPredictors {
 public:
  // `rig` is empty when the cameras are disabled (then only the route model can be used).
  BatchedPredictors(const PerceptionConfig& config, const std::optional<CameraRig>& rig, const BevSpec& bev,
                    PredictorUse use);
  ~BatchedPredictors();
  BatchedPredictors(const BatchedPredictors&) = delete;
  BatchedPredictors& operator=(const BatchedPredictors&) = delete;

  const PredictorUse& use() const { return use_; }
  int bev_classes() const;  // planes of one BEV prediction (0 without the BEV model)

  // Per request: the rig's images packed (cameras x height x width x 3, rig order).
  // RunBev writes classes x plane bytes to each `planes[k]` (255 / 0).
  void RunBev(const std::vector<const std::uint8_t*>& images, const std::vector<std::uint8_t*>& planes);
  // RunStop writes the stop model's probability to each `*p[k]`.
  void RunStop(const std::vector<const std::uint8_t*>& images, const std::vector<float*>& p);
  // Per request: road, lane (the observation's BEV size), targets (5 x 2, m, ego frame) -> route (same size).
  void RunRoute(const std::vector<const std::uint8_t*>& road, const std::vector<const std::uint8_t*>& lane,
                const std::vector<const float*>& targets, const std::vector<std::uint8_t*>& route);

 private:
  struct Models;
  std::unique_ptr<Models> m_;
  PredictorUse use_;
  std::optional<CameraRig> rig_;
  BevSpec bev_;
};

}  // namespace sd
