#include "perception/route_generator.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/config_error.hpp"
#include "perception/json_config.hpp"
#include "perception/route_generator_network.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {
using nlohmann::json;
namespace F = torch::nn::functional;

namespace {

// Integer-pixel shift of (N, C, H, W) by (dr, dc) per sample (content moves down/right), zero fill.
torch::Tensor ShiftPlanes(const torch::Tensor& x, const std::vector<std::array<int, 2>>& shift) {
  torch::Tensor out = torch::zeros_like(x);
  const int h = static_cast<int>(x.size(2)), w = static_cast<int>(x.size(3));
  for (std::size_t b = 0; b < shift.size(); ++b) {
    const int dr = shift[b][0], dc = shift[b][1];
    if (std::abs(dr) >= h || std::abs(dc) >= w) continue;
    const int src_r = std::max(0, -dr), dst_r = std::max(0, dr), rows = h - std::abs(dr);
    const int src_c = std::max(0, -dc), dst_c = std::max(0, dc), cols = w - std::abs(dc);
    out[b].narrow(1, dst_r, rows).narrow(2, dst_c, cols).copy_(x[b].narrow(1, src_r, rows).narrow(2, src_c, cols));
  }
  return out;
}

}  // namespace

// ---- metrics ------------------------------------------------------------------------------

double MaskCounts::iou() const { return tp + fp + fn == 0 ? 1.0 : double(tp) / double(tp + fp + fn); }
double MaskCounts::precision() const { return tp + fp == 0 ? 1.0 : double(tp) / double(tp + fp); }
double MaskCounts::recall() const { return tp + fn == 0 ? 1.0 : double(tp) / double(tp + fn); }
MaskCounts& MaskCounts::operator+=(const MaskCounts& o) {
  tp += o.tp;
  fp += o.fp;
  fn += o.fn;
  return *this;
}

MaskCounts CountMaskOverlap(const torch::Tensor& predicted, const torch::Tensor& label) {
  const torch::Tensor p = predicted.to(torch::kBool), y = label.to(torch::kBool);
  MaskCounts m;
  m.tp = (p & y).sum().item<std::int64_t>();
  m.fp = (p & ~y).sum().item<std::int64_t>();
  m.fn = (~p & y).sum().item<std::int64_t>();
  return m;
}

// ---- inputs -------------------------------------------------------------------------------

torch::Tensor RouteInputPlanes(const std::uint8_t* road, const std::uint8_t* lane, std::int64_t sample_stride,
                               int batch, int size, torch::Device device) {
  const std::int64_t kPlane = std::int64_t{size} * size;
  torch::Tensor out = torch::empty({batch, 2, size, size}, torch::kFloat);
  float* o = out.data_ptr<float>();
  for (int b = 0; b < batch; ++b) {
    const std::uint8_t* src[2] = {road + b * sample_stride, lane + b * sample_stride};
    for (int p = 0; p < 2; ++p) {
      float* dst = o + (std::int64_t{b} * 2 + p) * kPlane;
      for (std::int64_t i = 0; i < kPlane; ++i) dst[i] = src[p][i] > 0 ? 1.0f : 0.0f;
    }
  }
  return out.to(device);
}

// ---- task ---------------------------------------------------------------------------------

RouteTask::RouteTask(RouteConfig config, std::string source)
    : config_(std::move(config)),
      source_(std::move(source)),
      net_(std::make_shared<RouteNetImpl>(config_)),
      resample_{config_.bev_size, config_.bev_size} {}
RouteTask::~RouteTask() = default;

std::shared_ptr<torch::nn::Module> RouteTask::module() { return net_; }

void RouteTask::CheckDataset(const DatasetReader& reader) const {
  if (reader.episodes() == 0)
    throw ConfigError(reader.dir(), "episodes", "no usable episode", "collect one with `sumodrive collect`");
  for (int s = 0; s < reader.episodes(); ++s) {
    const EpisodeMeta& m = reader.episode_meta(s);
    const std::string where = "episode " + std::to_string(m.episode) + " (" + m.town + ")";
    if (m.bev_planes < 3)
      throw ConfigError(reader.dir(), "bev_planes",
                        where + " has " + std::to_string(m.bev_planes) +
                            " BEV planes; the route model needs road (0), route (1) and lane (2)",
                        "collect the dataset with the 15-plane privileged BEV");
    const int size = config_.bev_size, k = m.bev_width / size;
    if (m.bev_height != m.bev_width || k < 1 || m.bev_width != k * size ||
        std::abs(m.bev_pixels_per_meter - k * config_.bev_pixels_per_meter) > 1e-9) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "%s has a %dx%d BEV at %g px/m; the route model (%d px at %g px/m) needs that geometry or an "
                    "integer factor finer over the same metres",
                    where.c_str(), m.bev_height, m.bev_width, m.bev_pixels_per_meter, size,
                    config_.bev_pixels_per_meter);
      throw ConfigError(reader.dir(), "model.bev_size", buf,
                        "set model.bev_size and model.bev_pixels_per_meter to the dataset's or e.g. half of both");
    }
    data_size_ = m.bev_width;
  }
}

void RouteTask::BatchTensors(const Batch& batch, torch::Device device, torch::Tensor& planes, torch::Tensor& targets,
                             torch::Tensor& labels) const {
  const int size = data_size_ > 0 ? data_size_ : config_.bev_size;
  const std::int64_t kPlane = std::int64_t{size} * size;
  const int n = batch.size;
  if (n <= 0 || batch.bev.size() % (std::size_t(n) * kPlane) != 0 || batch.target_ego.size() != std::size_t(n) * 10)
    throw std::invalid_argument("RouteTask: batch without " + std::to_string(size) + "x" + std::to_string(size) +
                                " BEV planes or 5 targets per sample");
  const std::int64_t stride = static_cast<std::int64_t>(batch.bev.size() / n);
  if (stride < 3 * kPlane) throw std::invalid_argument("RouteTask: batch BEV has fewer than 3 planes");
  if (data_size_ == 0 && stride != bev::kNumPlanes * kPlane)
    throw std::invalid_argument("RouteTask: without CheckDataset the batch must hold the 15 planes at the model's " +
                                std::to_string(size) + " px (call CheckDataset to train on a finer dataset)");
  const int k = size / config_.bev_size;
  planes = OrPool(RouteInputPlanes(batch.bev.data() + bev::kRoad * kPlane, batch.bev.data() + bev::kLane * kPlane,
                                   stride, n, size, device),
                  k);
  torch::Tensor bev =
      torch::from_blob(const_cast<std::uint8_t*>(batch.bev.data()), {n, stride / kPlane, size, size}, torch::kUInt8);
  labels = OrPool(bev.narrow(1, bev::kRoute, 1).gt(0).to(torch::kFloat).to(device), k);
  targets = torch::from_blob(const_cast<float*>(batch.target_ego.data()), {n, kDatasetTargets, 2}, torch::kFloat)
                .clone()
                .to(device);
}

torch::Tensor RouteTask::Forward(const torch::Tensor& planes, const torch::Tensor& targets_m) {
  return net_->forward(planes, targets_m);
}

torch::Tensor RouteTask::Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng, TaskStats& stats) {
  torch::Tensor planes, targets, labels;
  BatchTensors(batch, device, planes, targets, labels);
  const int n = batch.size;
  // Augmentation: a shift of the whole scene (planes, label and targets together), then noise on
  // the waypoints. Integer pixels; the targets move by the same metres.
  if (config_.shift_m > 0) {
    const double ppm = config_.bev_pixels_per_meter;
    std::uniform_int_distribution<int> px(-int(config_.shift_m * ppm), int(config_.shift_m * ppm));
    std::vector<std::array<int, 2>> shift(n);
    torch::Tensor delta = torch::zeros({n, 1, 2});
    for (int b = 0; b < n; ++b) {
      shift[b] = {px(rng), px(rng)};
      delta[b][0][0] = -shift[b][0] / ppm;  // content down = ego-frame backwards
      delta[b][0][1] = -shift[b][1] / ppm;  // content right = ego-frame right
    }
    planes = ShiftPlanes(planes, shift);
    labels = ShiftPlanes(labels, shift);
    targets = targets + delta.to(device);
  }
  if (config_.target_noise_m > 0) {
    std::normal_distribution<float> g(0.0f, static_cast<float>(config_.target_noise_m));
    torch::Tensor noise = torch::empty({n, kDatasetTargets, 2});
    float* p = noise.data_ptr<float>();
    for (std::int64_t i = 0; i < noise.numel(); ++i) p[i] = g(rng);
    targets = targets + noise.to(device);
  }
  const torch::Tensor logits = net_->forward(planes, targets);
  const torch::Tensor bce = F::binary_cross_entropy_with_logits(
      logits, labels,
      F::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(torch::full({1}, config_.pos_weight, logits.options())));
  torch::Tensor loss = bce;
  stats["bce"] = bce.item<double>();
  if (config_.dice_weight > 0) {
    const torch::Tensor p = torch::sigmoid(logits);
    const torch::Tensor dice = 1 - (2 * (p * labels).sum() + 1) / (p.sum() + labels.sum() + 1);
    loss = loss + config_.dice_weight * dice;
    stats["dice"] = dice.item<double>();
  }
  {
    torch::NoGradGuard no_grad;
    stats["iou"] =
        CountMaskOverlap(logits.detach() >= std::log(config_.threshold / (1 - config_.threshold)), labels).iou();
  }
  stats["loss"] = loss.item<double>();
  return loss;
}

void RouteTask::ResetMetrics() {
  counts_ = {};
  frames_ = 0;
}

void RouteTask::AccumulateMetrics(const Batch& batch, torch::Device device) {
  torch::NoGradGuard no_grad;
  torch::Tensor planes, targets, labels;
  BatchTensors(batch, device, planes, targets, labels);
  const torch::Tensor logits = net_->forward(planes, targets);
  counts_ += CountMaskOverlap(logits >= std::log(config_.threshold / (1 - config_.threshold)), labels);
  frames_ += batch.size;
}

json RouteTask::Metrics() const {
  return {{"model", "route"},
          {"iou", counts_.iou()},
          {"precision", counts_.precision()},
          {"recall", counts_.recall()},
          {"frames", frames_}};
}

std::string RouteTask::MetricsTable() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "metric      value\n"
                "route IoU   %.4f\n"
                "precision   %.4f\n"
                "recall      %.4f\n"
                "frames      %lld\n",
                counts_.iou(), counts_.precision(), counts_.recall(), static_cast<long long>(frames_));
  return buf;
}

double RouteTask::Score(const json& metrics) const { return metrics.at("iou").get<double>(); }

json RouteTask::ModelMeta() const {
  return {{"config", RouteConfigJson(config_)},
          {"bev",
           {{"height", config_.bev_size},
            {"width", config_.bev_size},
            {"pixels_per_meter", config_.bev_pixels_per_meter}}}};
}

void RouteTask::CheckCompatible(const json& checkpoint_meta, const std::string& checkpoint_path) const {
  // What shapes the network or the meaning of its input; training-only keys (pos_weight,
  // dice_weight, target_noise_m, shift_m) and the run-time threshold may differ.
  static const char* kShapeKeys[] = {"d_model",  "heads",        "self_layers",   "cross_layers",
                                     "channels", "input_stride", "target_scale_m"};
  const json ours = ModelMeta();
  const json none = json::object();
  const json& theirs_config =
      checkpoint_meta.contains("config") && checkpoint_meta["config"].is_object() ? checkpoint_meta["config"] : none;
  for (const char* key : kShapeKeys)
    RequireSame(ours["config"][key], theirs_config.contains(key) ? theirs_config[key] : json(),
                std::string("model.") + key, checkpoint_path);
  RequireSame(ours["bev"], checkpoint_meta.contains("bev") ? checkpoint_meta["bev"] : json(), "bev", checkpoint_path);
}

void RouteTask::UseObservation(const BevSpec& obs, const std::string& key) {
  resample_ = PlanRouteResample(RouteBevSpec(config_), obs, key);
}

torch::Tensor RouteTask::PredictMask(const torch::Tensor& planes, const torch::Tensor& targets) {
  const double th = config_.threshold;
  const torch::Tensor logits =
      RouteLogitsToObservation(net_->forward(RouteInputToModel(planes, resample_), targets), resample_);
  return (logits >= std::log(th / (1 - th))).to(torch::kUInt8).mul_(255).to(torch::kCPU).contiguous();
}

void RouteTask::Predict(const std::uint8_t* road, const std::uint8_t* lane, const float* targets_ego,
                        std::uint8_t* route_out, torch::Device device) {
  torch::NoGradGuard no_grad;
  net_->eval();
  const int size = resample_.obs_size;
  const torch::Tensor planes = RouteInputPlanes(road, lane, 0, 1, size, device);
  const torch::Tensor targets =
      torch::from_blob(const_cast<float*>(targets_ego), {1, kDatasetTargets, 2}, torch::kFloat).clone().to(device);
  const torch::Tensor mask = PredictMask(planes, targets);
  std::memcpy(route_out, mask.data_ptr<std::uint8_t>(), static_cast<std::size_t>(size) * size);
}

void RouteTask::PredictBatch(const std::vector<const std::uint8_t*>& road, const std::vector<const std::uint8_t*>& lane,
                             const std::vector<const float*>& targets, const std::vector<std::uint8_t*>& route,
                             torch::Device device) {
  if (road.empty()) return;
  if (lane.size() != road.size() || targets.size() != road.size() || route.size() != road.size())
    throw std::invalid_argument("RouteTask::PredictBatch: road, lane, targets and route differ in length");
  c10::InferenceMode inference;
  net_->eval();
  const int size = resample_.obs_size;
  const std::size_t plane = static_cast<std::size_t>(size) * size;
  const std::int64_t n = static_cast<std::int64_t>(road.size());
  std::vector<torch::Tensor> planes;
  torch::Tensor t = torch::empty({n, kDatasetTargets, 2}, torch::kFloat);
  for (std::size_t k = 0; k < road.size(); ++k) {
    planes.push_back(RouteInputPlanes(road[k], lane[k], 0, 1, size, torch::kCPU));
    std::memcpy(t.data_ptr<float>() + k * kDatasetTargets * 2, targets[k], sizeof(float) * kDatasetTargets * 2);
  }
  const torch::Tensor mask = PredictMask(torch::cat(planes).to(device), t.to(device));
  for (std::size_t k = 0; k < route.size(); ++k)
    std::memcpy(route[k], mask.data_ptr<std::uint8_t>() + k * plane, plane);
}

std::unique_ptr<PerceptionTask> MakeRouteTask(const json& config, const std::string& source) {
  return std::make_unique<RouteTask>(ReadRouteConfig(config, source), source);
}

}  // namespace sd
