#include "rl/predictor_server.hpp"

namespace sd {

PredictorUse PredictorsUsed(const ObservationConfig& observation) {
  PredictorUse use;
  for (ChannelKey key : AllChannelKeys()) {
    const SourceKind source = observation.source(key);
    if (!IsPredicted(source)) continue;
    if (key == ChannelKey::Route)
      use.route = use.route || source == SourceKind::Predicted;
    else if (key == ChannelKey::StopZone)
      use.stop = true;
    else
      use.bev = true;
  }
  return use;
}

namespace {

std::optional<CameraRig> RigOf(const EnvConfig& config) {
  if (!config.cameras.enabled) return std::nullopt;
  return config.cameras.rig;
}

std::size_t ImageBytes(const EnvConfig& config) {
  std::size_t bytes = 0;
  if (config.cameras.enabled)
    for (const CameraSpec& c : config.cameras.rig.cameras) bytes += std::size_t{3} * c.width * c.height;
  return bytes;
}

}  // namespace

PredictorServer::PredictorServer(const EnvConfig& config)
    : models_(config.observation.perception, RigOf(config), config.bev, PredictorsUsed(config.observation)) {
  const std::size_t plane = static_cast<std::size_t>(config.bev.width) * config.bev.height;
  area_ = MakePredictorArea(ImageBytes(config), static_cast<std::size_t>(models_.bev_classes()) * plane, plane);
}

void PredictorServer::Serve(const std::vector<WorkerSlot*>& slots, const std::vector<std::uint8_t*>& areas) {
  std::vector<const std::uint8_t*> bev_in, stop_in, road, lane;
  std::vector<std::uint8_t*> bev_out, route_out;
  std::vector<float*> stop_out;
  std::vector<const float*> targets;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    WorkerSlot& s = *slots[k];
    std::uint8_t* a = areas[k];
    if (s.want_bev) {
      bev_in.push_back(a + area_.images);
      bev_out.push_back(a + area_.bev);
    }
    if (s.want_stop) {
      stop_in.push_back(a + area_.images);
      stop_out.push_back(&s.stop_p);
    }
    if (s.want_route) {
      road.push_back(a + area_.road);
      lane.push_back(a + area_.lane);
      targets.push_back(s.route_targets);
      route_out.push_back(a + area_.route);
    }
  }
  for (std::size_t n : {bev_in.size(), stop_in.size(), road.size()}) {
    passes_ += n > 0 ? 1 : 0;
    requests_ += static_cast<long>(n);
  }
  models_.RunBev(bev_in, bev_out);
  models_.RunStop(stop_in, stop_out);
  models_.RunRoute(road, lane, targets, route_out);
}

std::shared_ptr<PredictorServer> MakePredictorServer(const EnvConfig& config) {
  if (!PredictorsUsed(config.observation).any()) return nullptr;
  return std::make_shared<PredictorServer>(config);
}

}  // namespace sd
