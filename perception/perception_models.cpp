#include "perception/perception_models.hpp"

#include <algorithm>
#include <filesystem>

#include "core/config_error.hpp"
#include "perception/bev_resample.hpp"
#include "perception/perception_checkpoint.hpp"

namespace sd {
namespace {

std::string ObsKey(const std::string& key) { return "observation." + key; }

// Loads a checkpoint for observation.<key>, naming the config key on failure.
std::unique_ptr<PerceptionTask> LoadFor(const std::string& path, const char* type, const std::string& key,
                                        torch::Device device) {
  const std::string models_key = std::string("observation.models.") + type;
  if (!std::filesystem::exists(path))
    throw ConfigError("", ObsKey(key), "the " + std::string(type) + " model '" + path + "' does not exist",
                      "train one (sumodrive train-perception) or set " + models_key);
  try {
    return LoadPerceptionModel(path, type, device);
  } catch (const ConfigError& e) {
    throw ConfigError("", ObsKey(key), std::string("cannot use ") + models_key + ": " + e.what());
  }
}

}  // namespace

torch::Device PerceptionDevice(const std::string& name) {
  torch::Device device{torch::kCPU};
  try {
    device = torch::Device(name);
  } catch (const std::exception&) {
    throw ConfigError("", "observation.device", "unknown device '" + name + "'", "use cpu or cuda");
  }
  if (device.is_cuda() && !torch::cuda::is_available())
    throw ConfigError("", "observation.device", "CUDA is not available in this build or on this machine", "use cpu");
  return device;
}

void PerceptionModels::LoadBev(const std::string& path, const CameraRig& rig, const BevSpec& obs,
                               const std::string& key) {
  bev_owner = LoadFor(path, "bev", key, device);
  bev = dynamic_cast<BevSegmentationTask*>(bev_owner.get());
  if (!bev) throw ConfigError(path, "model_type", "not a BEV segmentation model");
  try {
    bev->CheckRig(rig, "the env's cameras (cameras.rig)");
  } catch (const ConfigError& e) {
    throw ConfigError("", ObsKey(key), "cannot use " + path + ": " + e.problem(), e.hint());
  }
  // Another size and px/m over the same metres is resampled (nearest); another area is refused.
  const BevSpec& ms = bev->config().bev;
  if (!SameBevCoverage(ms, obs))
    throw ConfigError("", ObsKey(key),
                      "the BEV model " + path + " predicts " + DescribeBevGeometry(ms) +
                          ", the observation (bev.size, bev.pixels_per_meter) is " + DescribeBevGeometry(obs) +
                          ": another area, cannot be resampled",
                      "set bev.size / bev.pixels_per_meter to cover the model's metres, or retrain the model");
  bev->SetOutputGeometry(obs);
}

int PerceptionModels::BevClass(const std::string& cls, const std::string& path, const std::string& key) const {
  const auto& classes = bev->classes();
  const auto it = std::find(classes.begin(), classes.end(), cls);
  if (it == classes.end()) {
    std::string have;
    for (const auto& c : classes) have += (have.empty() ? "" : ", ") + c;
    throw ConfigError("", ObsKey(key), "the BEV model " + path + " predicts [" + have + "], not '" + cls + "'",
                      "use a four-class BEV model (observation.models.bev) or another source for " + key);
  }
  return static_cast<int>(it - classes.begin());
}

void PerceptionModels::LoadRoute(const std::string& path, const BevSpec& obs, const std::string& key) {
  route_owner = LoadFor(path, "route", key, device);
  route = dynamic_cast<RouteTask*>(route_owner.get());
  if (!route) throw ConfigError(path, "model_type", "not a route model");
  route->UseObservation(obs, ObsKey(key));  // resampled by an integer factor, or refused naming the key
}

void PerceptionModels::LoadStop(const std::string& path, const CameraRig& rig, const std::string& key) {
  stop_owner = LoadFor(path, "stop", key, device);
  stop = dynamic_cast<StopTask*>(stop_owner.get());
  if (!stop) throw ConfigError(path, "model_type", "not a stop model");
  const std::string& name = stop->config().camera;
  const auto& cams = rig.cameras;
  for (std::size_t k = 0; k < cams.size(); ++k)
    if (cams[k].name == name) stop_camera = static_cast<int>(k);
  if (stop_camera < 0)
    throw ConfigError("", ObsKey(key), "the stop model looks through camera '" + name + "', the rig has none",
                      "add a camera named '" + name + "' to cameras.rig");
  const nlohmann::json cam = stop->ModelMeta().value("camera", nlohmann::json::object());
  const int w = cam.value("width", 0), h = cam.value("height", 0);
  const CameraSpec& c = cams[static_cast<std::size_t>(stop_camera)];
  if (w > 0 && h > 0 && (w != c.width || h != c.height))
    throw ConfigError("", ObsKey(key),
                      "the stop model was trained on " + std::to_string(w) + "x" + std::to_string(h) + " images of '" +
                          name + "', the rig's are " + std::to_string(c.width) + "x" + std::to_string(c.height),
                      "use the rig the model was trained with");
}

}  // namespace sd
