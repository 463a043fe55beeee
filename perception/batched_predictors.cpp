#include "perception/batched_predictors.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/config_error.hpp"
#include "perception/bev_network.hpp"
#include "perception/camera_preprocess.hpp"
#include "perception/dataset/dataset_frame.hpp"
#include "perception/perception_models.hpp"

namespace sd {

struct BatchedPredictors::Models {
  PerceptionModels models;
  std::shared_ptr<BevNetworkImpl> bev_net;
};

BatchedPredictors::BatchedPredictors(const PerceptionConfig& config, const std::optional<CameraRig>& rig,
                                     const BevSpec& bev, PredictorUse use)
    : m_(std::make_unique<Models>()), use_(use), rig_(rig), bev_(bev) {
  PerceptionModels& m = m_->models;
  m.device = PerceptionDevice(config.device);
  if ((use.bev || use.stop) && !rig_)
    throw ConfigError("", use.bev ? "observation.road" : "observation.stop_zone", "predicted sources need the cameras",
                      "set cameras.enabled: true");
  if (use.bev) {
    m.LoadBev(config.bev_model, *rig_, bev_, "road");
    m_->bev_net = std::dynamic_pointer_cast<BevNetworkImpl>(m.bev->module());
    if (!m_->bev_net) throw std::logic_error("BatchedPredictors: the BEV task's module is not a BevNetwork");
  }
  if (use.route) m.LoadRoute(config.route_model, bev_, "route");
  if (use.stop) m.LoadStop(config.stop_model, *rig_, "stop_zone");
}

BatchedPredictors::~BatchedPredictors() = default;

int BatchedPredictors::bev_classes() const {
  const BevSegmentationTask* bev = m_->models.bev;
  return bev ? static_cast<int>(bev->classes().size()) : 0;
}

namespace {

// The requests' packed rig images (or camera `only` of each) as one (N * cams, h, w, 3) tensor.
torch::Tensor PackImages(const std::vector<const std::uint8_t*>& images, const CameraRig& rig, int only) {
  const int cams = static_cast<int>(rig.cameras.size());
  const int h = rig.cameras[0].height, w = rig.cameras[0].width;
  const std::size_t one = static_cast<std::size_t>(h) * w * 3;
  const int per = only < 0 ? cams : 1;
  const std::int64_t n = static_cast<std::int64_t>(images.size());
  torch::Tensor rgb = torch::empty({n * per, h, w, 3}, torch::kUInt8);
  std::uint8_t* dst = rgb.data_ptr<std::uint8_t>();
  for (std::size_t k = 0; k < images.size(); ++k) {
    const std::uint8_t* src = images[k] + (only < 0 ? 0 : static_cast<std::size_t>(only) * one);
    std::memcpy(dst + k * per * one, src, per * one);
  }
  return rgb;
}

}  // namespace

// BevSegmentationTask::Masks on the requests stacked along the batch dimension (resampled to
// the observation's geometry).
void BatchedPredictors::RunBev(const std::vector<const std::uint8_t*>& images,
                               const std::vector<std::uint8_t*>& planes) {
  if (images.empty()) return;
  if (!m_->bev_net) throw std::logic_error("BatchedPredictors::RunBev: no BEV model loaded");
  BevSegmentationTask& bev = *m_->models.bev;
  const torch::Tensor mask = bev.Masks(PackImages(images, bev.config().rig, -1), m_->models.device);
  const std::size_t one = static_cast<std::size_t>(mask.numel()) / images.size();
  for (std::size_t k = 0; k < planes.size(); ++k) std::memcpy(planes[k], mask.data_ptr<std::uint8_t>() + k * one, one);
}

// As StopTask::Probability, on the stop camera's image of each request.
void BatchedPredictors::RunStop(const std::vector<const std::uint8_t*>& images, const std::vector<float*>& p) {
  if (images.empty()) return;
  StopTask* stop = m_->models.stop;
  if (!stop) throw std::logic_error("BatchedPredictors::RunStop: no stop model loaded");
  c10::InferenceMode inference;
  const torch::Tensor rgb = PackImages(images, *rig_, m_->models.stop_camera).to(m_->models.device);
  const torch::Tensor x = stop->Preprocess(rgb);
  const torch::Tensor prob = torch::sigmoid(stop->net()->forward(x)).to(torch::kCPU).contiguous().view({-1});
  for (std::size_t k = 0; k < p.size(); ++k) *p[k] = prob.data_ptr<float>()[k];
}

// RouteTask::PredictBatch: the requests stacked along the batch dimension.
void BatchedPredictors::RunRoute(const std::vector<const std::uint8_t*>& road,
                                 const std::vector<const std::uint8_t*>& lane, const std::vector<const float*>& targets,
                                 const std::vector<std::uint8_t*>& route) {
  if (road.empty()) return;
  RouteTask* task = m_->models.route;
  if (!task) throw std::logic_error("BatchedPredictors::RunRoute: no route model loaded");
  task->PredictBatch(road, lane, targets, route, m_->models.device);
}

}  // namespace sd
