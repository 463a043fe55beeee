// PerceptionModels: the checkpoints behind a PerceptionStack (BEV segmentation, route
// generator, stop classifier), each loaded on the first channel that needs it and checked
// against the env: its camera rig (camera frames, px) and the observation's BEV geometry
// (BevSpec). Errors are ConfigErrors naming observation.<key>, the channel that asked. Torch
// side of the stack: include only from perception implementation files.
#pragma once

#include <torch/torch.h>

#include <memory>
#include <string>

#include "perception/bev_segmentation.hpp"
#include "perception/perception_task.hpp"
#include "perception/route_generator.hpp"
#include "perception/stop_classifier.hpp"
#include "render/bev/bev_spec.hpp"
#include "render/camera/camera_rig.hpp"

namespace sd {

// The torch device of observation.device (cpu | cuda | cuda:N); ConfigError when the name is
// unknown or CUDA is not available.
torch::Device PerceptionDevice(const std::string& name);

struct PerceptionModels {
  torch::Device device{torch::kCPU};
  std::unique_ptr<PerceptionTask> bev_owner, route_owner, stop_owner;
  BevSegmentationTask* bev = nullptr;
  RouteTask* route = nullptr;
  StopTask* stop = nullptr;
  int stop_camera = -1;  // index of the stop model's camera in the env's rig

  // Loads the BEV model at `path` for observation.<key>; it must look through `rig` and
  // predict the observation's geometry `obs`.
  void LoadBev(const std::string& path, const CameraRig& rig, const BevSpec& obs, const std::string& key);
  // The index of class `cls` in the output of the BEV model (loaded from `path`).
  int BevClass(const std::string& cls, const std::string& path, const std::string& key) const;
  // Loads the route model at `path` for observations of geometry `obs` (RouteTask::UseObservation:
  // resampled by an integer factor over the same metres, else ConfigError naming observation.<key>).
  void LoadRoute(const std::string& path, const BevSpec& obs, const std::string& key);
  // Loads the stop model at `path` and finds its camera (name and image size) in `rig`.
  void LoadStop(const std::string& path, const CameraRig& rig, const std::string& key);
};

}  // namespace sd
