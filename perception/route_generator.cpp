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
                               int batch, torch::Device device) {
  constexpr std::int64_t kPlane = std::int64_t{kRouteBevSize} * kRouteBevSize;
  torch::Tensor out = torch::empty({batch, 2, kRouteBevSize, kRouteBevSize}, torch::kFloat);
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
    : config_(std::move(config)), source_(std::move(source)), net_(std::make_shared<RouteNetImpl>(config_)) {}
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
    if (m.bev_height != kRouteBevSize || m.bev_width != kRouteBevSize ||
        m.bev_pixels_per_meter != kRoutePixelsPerMeter) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s has a %dx%d BEV at %g px/m; the route model needs 192x192 at 5 px/m",
                    where.c_str(), m.bev_height, m.bev_width, m.bev_pixels_per_meter);
      throw ConfigError(reader.dir(), "bev_height/bev_width/bev_pixels_per_meter", buf,
                        "collect the dataset with the default BEV geometry");
    }
  }
}

void RouteTask::BatchTensors(const Batch& batch, torch::Device device, torch::Tensor& planes, torch::Tensor& targets,
                             torch::Tensor& labels) const {
  constexpr std::int64_t kPlane = std::int64_t{kRouteBevSize} * kRouteBevSize;
  const int n = batch.size;
  if (n <= 0 || batch.bev.size() % (std::size_t(n) * kPlane) != 0 || batch.target_ego.size() != std::size_t(n) * 10)
    throw std::invalid_argument("RouteTask: batch without 192x192 BEV planes or 5 targets per sample");
  const std::int64_t stride = static_cast<std::int64_t>(batch.bev.size() / n);
  if (stride < 3 * kPlane) throw std::invalid_argument("RouteTask: batch BEV has fewer than 3 planes");
  planes = RouteInputPlanes(batch.bev.data() + bev::kRoad * kPlane, batch.bev.data() + bev::kLane * kPlane, stride, n,
                            device);
  torch::Tensor bev = torch::from_blob(const_cast<std::uint8_t*>(batch.bev.data()),
                                       {n, stride / kPlane, kRouteBevSize, kRouteBevSize}, torch::kUInt8);
  labels = bev.narrow(1, bev::kRoute, 1).gt(0).to(torch::kFloat).to(device);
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
    std::uniform_int_distribution<int> px(-int(config_.shift_m * kRoutePixelsPerMeter),
                                          int(config_.shift_m * kRoutePixelsPerMeter));
    std::vector<std::array<int, 2>> shift(n);
    torch::Tensor delta = torch::zeros({n, 1, 2});
    for (int b = 0; b < n; ++b) {
      shift[b] = {px(rng), px(rng)};
      delta[b][0][0] = -shift[b][0] / kRoutePixelsPerMeter;  // content down = ego-frame backwards
      delta[b][0][1] = -shift[b][1] / kRoutePixelsPerMeter;  // content right = ego-frame right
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
          {"bev", {{"height", kRouteBevSize}, {"width", kRouteBevSize}, {"pixels_per_meter", kRoutePixelsPerMeter}}}};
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

void RouteTask::Predict(const std::uint8_t* road, const std::uint8_t* lane, const float* targets_ego,
                        std::uint8_t* route_out, torch::Device device) {
  torch::NoGradGuard no_grad;
  net_->eval();
  const torch::Tensor planes = RouteInputPlanes(road, lane, 0, 1, device);
  const torch::Tensor targets =
      torch::from_blob(const_cast<float*>(targets_ego), {1, kDatasetTargets, 2}, torch::kFloat).clone().to(device);
  const torch::Tensor mask = (net_->forward(planes, targets) >= std::log(config_.threshold / (1 - config_.threshold)))
                                 .to(torch::kUInt8)
                                 .mul_(255)
                                 .to(torch::kCPU)
                                 .contiguous();
  std::memcpy(route_out, mask.data_ptr<std::uint8_t>(), std::size_t{kRouteBevSize} * kRouteBevSize);
}

std::unique_ptr<PerceptionTask> MakeRouteTask(const json& config, const std::string& source) {
  return std::make_unique<RouteTask>(ReadRouteConfig(config, source), source);
}

}  // namespace sd
