#include "perception/stop_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/config_error.hpp"
#include "perception/json_config.hpp"

namespace sd {
using nlohmann::json;
namespace F = torch::nn::functional;

namespace {
// The config keys that change the network or what it sees: a checkpoint must agree on them.
const char* const kShapeKeys[] = {"camera", "input_width", "input_height", "width_multiplier", "depth_multiplier"};
// What the network sees, checked when present in the checkpoint (older ones lack it: no crop).
const char* const kViewKeys[] = {"crop_top", "crop_bottom", "crop_left", "crop_right"};
// EfficientNet halves the image five times.
constexpr int kMinInput = 32;

std::string Size(int width, int height) { return std::to_string(width) + "x" + std::to_string(height) + " px"; }

std::string Join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return "[" + s + "]";
}

// Eval mode for a scope, the previous mode restored on exit.
class EvalScope {
 public:
  explicit EvalScope(torch::nn::Module& m) : m_(m), was_training_(m.is_training()) { m_.eval(); }
  ~EvalScope() { m_.train(was_training_); }
  EvalScope(const EvalScope&) = delete;
  EvalScope& operator=(const EvalScope&) = delete;

 private:
  torch::nn::Module& m_;
  bool was_training_;
};
}  // namespace

// ---------------------------------------------------------------------------------------- config

StopConfig StopConfig::FromJson(const json& config, const std::string& source) {
  StopConfig c;
  JsonConfig j(config, source);
  j.Read("camera", c.camera);
  j.Read("crop_top", c.crop_top);
  j.Read("crop_bottom", c.crop_bottom);
  j.Read("crop_left", c.crop_left);
  j.Read("crop_right", c.crop_right);
  j.Read("input_width", c.input_width);
  j.Read("input_height", c.input_height);
  j.Read("width_multiplier", c.width_multiplier);
  j.Read("depth_multiplier", c.depth_multiplier);
  j.Read("dropout", c.dropout);
  j.Read("stochastic_depth", c.stochastic_depth);
  j.Read("pos_weight", c.pos_weight);
  j.Read("threshold", c.threshold);
  j.Read("augment", c.augment);
  j.RejectUnused();
  auto bad = [&](const std::string& key, const std::string& problem, const std::string& hint) {
    throw ConfigError(source, j.Path(key), problem, hint);
  };
  if (c.camera.empty()) bad("camera", "expected a camera name", "e.g. front");
  for (const auto& [key, value] : {std::pair<const char*, int>{"crop_top", c.crop_top},
                                   {"crop_bottom", c.crop_bottom},
                                   {"crop_left", c.crop_left},
                                   {"crop_right", c.crop_right}})
    if (value < 0) bad(key, "expected 0 or more px", "0 keeps the whole image");
  if (c.input_width < kMinInput) bad("input_width", "expected at least 32 px", "224 is the default");
  if (c.input_height < kMinInput) bad("input_height", "expected at least 32 px", "112 is the default");
  if (!(c.width_multiplier > 0 && c.width_multiplier <= 4))
    bad("width_multiplier", "expected a number in (0, 4]", "1.0 is EfficientNet-B0");
  if (!(c.depth_multiplier > 0 && c.depth_multiplier <= 4))
    bad("depth_multiplier", "expected a number in (0, 4]", "1.0 is EfficientNet-B0");
  if (!(c.dropout >= 0 && c.dropout < 1)) bad("dropout", "expected a probability in [0, 1)", "0.2 is the default");
  if (!(c.stochastic_depth >= 0 && c.stochastic_depth < 1))
    bad("stochastic_depth", "expected a probability in [0, 1)", "0 turns it off");
  if (!(c.pos_weight > 0)) bad("pos_weight", "expected a positive number", "3.0 is the default");
  if (!(c.threshold > 0 && c.threshold < 1)) bad("threshold", "expected a number in (0, 1)", "0.4 is the paper's");
  return c;
}

json StopConfig::ToJson() const {
  return {{"camera", camera},
          {"crop_top", crop_top},
          {"crop_bottom", crop_bottom},
          {"crop_left", crop_left},
          {"crop_right", crop_right},
          {"input_width", input_width},
          {"input_height", input_height},
          {"width_multiplier", width_multiplier},
          {"depth_multiplier", depth_multiplier},
          {"dropout", dropout},
          {"stochastic_depth", stochastic_depth},
          {"pos_weight", pos_weight},
          {"threshold", threshold},
          {"augment", augment}};
}

// ----------------------------------------------------------------------------------- preprocess

torch::Tensor PreprocessImages(const torch::Tensor& rgb, int width, int height) {
  if (rgb.dim() != 4 || rgb.size(3) != 3 || rgb.scalar_type() != torch::kUInt8)
    throw std::invalid_argument("PreprocessImages: expected (B, H, W, 3) uint8 RGB");
  torch::Tensor x = rgb.permute({0, 3, 1, 2}).to(torch::kFloat).contiguous();
  if (x.size(2) != height || x.size(3) != width) {
    const bool shrink = x.size(2) > height || x.size(3) > width;
    x = F::interpolate(x, F::InterpolateFuncOptions()
                              .size(std::vector<std::int64_t>{height, width})
                              .mode(torch::kBilinear)
                              .align_corners(false)
                              .antialias(shrink));
  }
  return x.mul_(1.0 / 255.0).sub_(0.5);
}

// -------------------------------------------------------------------------------------- metrics

double RocAuc(const std::vector<float>& scores, const std::vector<std::uint8_t>& labels) {
  if (scores.size() != labels.size()) throw std::invalid_argument("RocAuc: scores and labels differ in length");
  const std::size_t n = scores.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
  // Sum of the (1-based, mid-ranked over ties) ranks of the positives.
  double rank_sum = 0;
  std::int64_t pos = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && scores[order[j]] == scores[order[i]]) ++j;
    const double mid_rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (labels[order[k]]) {
        rank_sum += mid_rank;
        ++pos;
      }
    i = j;
  }
  const std::int64_t neg = static_cast<std::int64_t>(n) - pos;
  if (pos == 0 || neg == 0) return std::numeric_limits<double>::quiet_NaN();
  const double p = static_cast<double>(pos);
  return (rank_sum - p * (p + 1) / 2) / (p * static_cast<double>(neg));
}

BinaryMetrics ComputeBinaryMetrics(const std::vector<float>& scores, const std::vector<std::uint8_t>& labels,
                                   double threshold) {
  if (scores.size() != labels.size())
    throw std::invalid_argument("ComputeBinaryMetrics: scores and labels differ in length");
  BinaryMetrics m;
  std::int64_t tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const bool predicted = scores[i] >= threshold, actual = labels[i] != 0;
    tp += predicted && actual;
    fp += predicted && !actual;
    fn += !predicted && actual;
    m.positives += actual;
  }
  m.frames = static_cast<std::int64_t>(scores.size());
  m.precision = tp + fp > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fp) : 0.0;
  m.recall = tp + fn > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fn) : 0.0;
  m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0.0;
  m.auc = RocAuc(scores, labels);
  return m;
}

// ----------------------------------------------------------------------------------------- task

StopTask::StopTask(const StopConfig& config) : config_(config) {
  EfficientNetConfig net;
  net.num_outputs = 1;
  net.width_multiplier = config.width_multiplier;
  net.depth_multiplier = config.depth_multiplier;
  net.dropout = config.dropout;
  net.stochastic_depth = config.stochastic_depth;
  net_ = EfficientNet(net);
}

void StopTask::CheckDataset(const DatasetReader& reader) const {
  const std::string key = "model.camera";
  if (reader.episodes() == 0)
    throw ConfigError(reader.dir(), key, "the dataset has no readable episodes, so no camera images",
                      "collect a dataset first (sumodrive collect)");
  CameraBinding found;
  for (int slot = 0; slot < reader.episodes(); ++slot) {
    const EpisodeMeta& m = reader.episode_meta(slot);
    if (m.camera_names.empty() || m.camera_width <= 0 || m.camera_height <= 0)
      throw ConfigError(reader.dir(), key,
                        "the dataset has no camera images (episode " + reader.episode(slot).path() + ")",
                        "the stop classifier needs a dataset collected with the camera rig");
    const auto it = std::find(m.camera_names.begin(), m.camera_names.end(), config_.camera);
    if (it == m.camera_names.end())
      throw ConfigError(reader.dir(), key,
                        "the dataset's cameras are " + Join(m.camera_names) + ", not `" + config_.camera + "`",
                        "set model.camera to one of them");
    CameraBinding b;
    b.index = static_cast<int>(it - m.camera_names.begin());
    b.count = static_cast<int>(m.camera_names.size());
    b.width = m.camera_width;
    b.height = m.camera_height;
    if (slot > 0 &&
        (b.index != found.index || b.count != found.count || b.width != found.width || b.height != found.height))
      throw ConfigError(reader.dir(), key,
                        "episode " + reader.episode(slot).path() + " has another camera rig than the first episode",
                        "use one dataset collected with one rig");
    found = b;
  }
  if (camera_.width > 0 && (camera_.width != found.width || camera_.height != found.height))
    throw ConfigError(reader.dir(), key,
                      "the dataset's `" + config_.camera + "` camera is " + Size(found.width, found.height) +
                          ", this model was set up for " + Size(camera_.width, camera_.height) +
                          " (by its checkpoint or another dataset)",
                      "use a dataset collected with the same camera rig");
  camera_ = found;
}

void StopTask::RequireBound(const char* caller) const {
  if (camera_.index < 0)
    throw std::logic_error(std::string("StopTask::") + caller +
                           ": call CheckDataset first (it finds the camera in the dataset's rig)");
}

torch::Tensor StopTask::Augment(const torch::Tensor& x, std::mt19937_64& rng) const {
  const std::int64_t b = x.size(0), h = x.size(2), w = x.size(3);
  const int mx = std::max(1, static_cast<int>(std::lround(0.04 * static_cast<double>(w))));
  const int my = std::max(1, static_cast<int>(std::lround(0.04 * static_cast<double>(h))));
  std::uniform_real_distribution<float> brightness(-0.1F, 0.1F), contrast(0.8F, 1.25F), gain(0.9F, 1.1F);
  std::uniform_int_distribution<int> shift_x(-mx, mx), shift_y(-my, my);
  std::vector<float> add(b), mul(b), gains(b * 3);
  std::vector<int> dx(b), dy(b);
  for (std::int64_t i = 0; i < b; ++i) {
    add[i] = brightness(rng);
    mul[i] = contrast(rng);
    for (int c = 0; c < 3; ++c) gains[i * 3 + c] = gain(rng);
    dx[i] = shift_x(rng);
    dy[i] = shift_y(rng);
  }
  const auto opt = torch::TensorOptions().dtype(torch::kFloat);
  const torch::Tensor t_add = torch::from_blob(add.data(), {b, 1, 1, 1}, opt).to(x.device());
  const torch::Tensor t_mul = torch::from_blob(mul.data(), {b, 1, 1, 1}, opt).to(x.device());
  const torch::Tensor t_gain = torch::from_blob(gains.data(), {b, 3, 1, 1}, opt).to(x.device());
  // Colour gain per channel, then contrast about the image mean, then brightness ([0, 1] values).
  torch::Tensor v = (x + 0.5) * t_gain;
  const torch::Tensor mean = v.mean({1, 2, 3}, /*keepdim=*/true);
  v = ((v - mean) * t_mul + mean + t_add).clamp_(0.0, 1.0);
  // Translation by whole pixels, edges replicated.
  const torch::Tensor padded = F::pad(v, F::PadFuncOptions({mx, mx, my, my}).mode(torch::kReplicate));
  std::vector<torch::Tensor> out;
  out.reserve(b);
  for (std::int64_t i = 0; i < b; ++i) out.push_back(padded[i].narrow(1, my + dy[i], h).narrow(2, mx + dx[i], w));
  return torch::stack(out).sub_(0.5);
}

torch::Tensor StopTask::Preprocess(const torch::Tensor& rgb) const {
  auto keep = [&](int dim, int first, int last, const char* key, const char* what) {
    const std::int64_t n = rgb.size(dim) - first - last;
    if (n < kMinInput)
      throw ConfigError("stop classifier", std::string("model.") + key,
                        "cutting " + std::to_string(first + last) + " " + what + " off a " +
                            std::to_string(rgb.size(dim)) + " px image leaves " + std::to_string(n) + ", fewer than 32",
                        "crop less (crop_top + crop_bottom, crop_left + crop_right)");
    return n;
  };
  torch::Tensor x = rgb;
  if (config_.crop_top > 0 || config_.crop_bottom > 0)
    x = x.narrow(
        1, config_.crop_top,
        keep(1, config_.crop_top, config_.crop_bottom, config_.crop_top > 0 ? "crop_top" : "crop_bottom", "rows"));
  if (config_.crop_left > 0 || config_.crop_right > 0)
    x = x.narrow(
        2, config_.crop_left,
        keep(2, config_.crop_left, config_.crop_right, config_.crop_left > 0 ? "crop_left" : "crop_right", "columns"));
  return PreprocessImages(x, config_.input_width, config_.input_height);
}

torch::Tensor StopTask::Logits(const Batch& batch, torch::Device device, std::mt19937_64* rng) {
  RequireBound("Logits");
  const std::int64_t b = batch.size;
  const std::int64_t image = static_cast<std::int64_t>(camera_.width) * camera_.height * 3;
  if (b <= 0 || static_cast<std::int64_t>(batch.rgb.size()) != b * camera_.count * image)
    throw std::invalid_argument("StopTask: Batch::rgb holds " + std::to_string(batch.rgb.size()) + " bytes, expected " +
                                std::to_string(b) + " frames x " + std::to_string(camera_.count) + " cameras x " +
                                Size(camera_.width, camera_.height) + " x 3 (was the loader told to decode cameras?)");
  const torch::Tensor all = torch::from_blob(const_cast<std::uint8_t*>(batch.rgb.data()),
                                             {b, camera_.count, camera_.height, camera_.width, 3}, torch::kUInt8);
  torch::Tensor x = Preprocess(all.select(1, camera_.index).to(device));
  if (rng) x = Augment(x, *rng);
  return net_->forward(x).select(1, 0);
}

torch::Tensor StopTask::Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng, TaskStats& stats) {
  const torch::Tensor logits = Logits(batch, device, config_.augment ? &rng : nullptr);
  const torch::Tensor labels =
      torch::from_blob(const_cast<std::uint8_t*>(batch.red_light.data()), {batch.size}, torch::kUInt8)
          .to(device, torch::kFloat);
  const torch::Tensor loss =
      F::binary_cross_entropy_with_logits(logits, labels,
                                          F::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(torch::full(
                                              {1}, config_.pos_weight, torch::TensorOptions().device(device))));
  {
    torch::NoGradGuard no_grad;
    stats["bce"] = loss.item<double>();
    const torch::Tensor predicted = torch::sigmoid(logits) >= config_.threshold;
    stats["accuracy"] = predicted.eq(labels > 0.5).to(torch::kFloat).mean().item<double>();
  }
  return loss;
}

void StopTask::ResetMetrics() {
  scores_.clear();
  labels_.clear();
}

void StopTask::AccumulateMetrics(const Batch& batch, torch::Device device) {
  torch::NoGradGuard no_grad;
  const torch::Tensor p = torch::sigmoid(Logits(batch, device, nullptr)).to(torch::kCPU).contiguous();
  const float* data = p.data_ptr<float>();
  scores_.insert(scores_.end(), data, data + p.numel());
  labels_.insert(labels_.end(), batch.red_light.begin(), batch.red_light.begin() + batch.size);
}

json StopTask::Metrics() const {
  const BinaryMetrics m = ComputeBinaryMetrics(scores_, labels_, config_.threshold);
  return {{"model", "stop"},
          {"precision", m.precision},
          {"recall", m.recall},
          {"f1", m.f1},
          {"auc", std::isnan(m.auc) ? json(nullptr) : json(m.auc)},
          {"threshold", config_.threshold},
          {"frames", m.frames},
          {"positives", m.positives}};
}

std::string StopTask::MetricsTable() const {
  const json m = Metrics();
  auto num = [](const json& v) {
    char buf[32];
    if (v.is_number())
      std::snprintf(buf, sizeof buf, "%9.4f", v.get<double>());
    else
      std::snprintf(buf, sizeof buf, "%9s", "n/a");
    return std::string(buf);
  };
  std::ostringstream s;
  s << "stop classifier: " << m["frames"].get<std::int64_t>() << " frames, " << m["positives"].get<std::int64_t>()
    << " affected by a red light, threshold " << m["threshold"].get<double>() << "\n";
  s << "precision    recall        f1       auc\n";
  s << num(m["precision"]) << " " << num(m["recall"]) << " " << num(m["f1"]) << " " << num(m["auc"]) << "\n";
  return s.str();
}

double StopTask::Score(const json& metrics) const {
  const auto it = metrics.find("f1");
  return it != metrics.end() && it->is_number() ? it->get<double>() : 0.0;
}

json StopTask::ModelMeta() const {
  return {{"config", config_.ToJson()},
          {"camera", {{"name", config_.camera}, {"width", camera_.width}, {"height", camera_.height}}}};
}

void StopTask::CheckCompatible(const json& checkpoint_meta, const std::string& checkpoint_path) const {
  auto member = [](const json& j, const char* key) {
    return j.is_object() && j.contains(key) ? j.at(key) : json(nullptr);
  };
  const json ours = config_.ToJson();
  const json theirs = member(checkpoint_meta, "config");
  for (const char* key : kShapeKeys)
    RequireSame(ours.at(key), member(theirs, key), std::string("model.") + key, checkpoint_path);
  for (const char* key : kViewKeys) {
    const json v = member(theirs, key);
    RequireSame(ours.at(key), v.is_null() ? json(0) : v, std::string("model.") + key, checkpoint_path);
  }
  const json camera = member(checkpoint_meta, "camera");
  const json width = member(camera, "width"), height = member(camera, "height");
  if (camera_.width > 0) {
    RequireSame(camera_.width, width, "camera.width", checkpoint_path);
    RequireSame(camera_.height, height, "camera.height", checkpoint_path);
  } else if (width.is_number_integer() && height.is_number_integer() && width.get<int>() > 0 && height.get<int>() > 0) {
    camera_.width = width.get<int>();
    camera_.height = height.get<int>();
  }
}

float StopTask::Probability(const std::uint8_t* rgb, int width, int height, torch::Device device) {
  if (camera_.width > 0 && (width != camera_.width || height != camera_.height))
    throw ConfigError("stop classifier", "model.camera",
                      "the `" + config_.camera + "` image is " + Size(width, height) + ", the model was trained on " +
                          Size(camera_.width, camera_.height),
                      "run with the camera rig the model was trained with");
  if (rgb == nullptr || width <= 0 || height <= 0) throw std::invalid_argument("StopTask::Probability: no image");
  torch::NoGradGuard no_grad;
  EvalScope eval(*net_);
  const torch::Tensor image =
      torch::from_blob(const_cast<std::uint8_t*>(rgb), {1, height, width, 3}, torch::kUInt8).to(device);
  return torch::sigmoid(net_->forward(Preprocess(image))).item<float>();
}

std::unique_ptr<PerceptionTask> MakeStopTask(const json& config, const std::string& source) {
  return std::make_unique<StopTask>(StopConfig::FromJson(config, source));
}

}  // namespace sd
