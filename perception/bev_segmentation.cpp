#include "perception/bev_segmentation.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/config_error.hpp"
#include "perception/bev_resample.hpp"
#include "perception/camera_preprocess.hpp"
#include "perception/camera_rig_json.hpp"
#include "perception/json_config.hpp"

namespace sd {
using nlohmann::json;
namespace F = torch::nn::functional;

namespace {

double DefaultPosWeight(const std::string& cls) {
  if (cls == "lane") return 8.0;
  if (cls == "vehicle") return 5.0;
  if (cls == "pedestrian") return 15.0;
  return 1.0;
}

// The paper's validation IoU (CARLA) per variant and class, for the table; -1 unknown.
double PaperIou(const std::vector<std::string>& classes, const std::string& cls) {
  const bool four = classes.size() == 4;
  if (cls == "road") return four ? 0.788 : 0.924;
  if (cls == "lane") return four ? 0.132 : 0.756;
  if (cls == "vehicle") return four ? 0.403 : -1;
  if (cls == "pedestrian") return four ? 0.013 : -1;
  return -1;
}

}  // namespace

int BevLabelPlane(const std::string& cls) {
  if (cls == "road") return bev::kRoad;
  if (cls == "lane") return bev::kLane;
  if (cls == "vehicle") return bev::kVehicles + bev::kHistory - 1;
  if (cls == "pedestrian") return bev::kPedestrians + bev::kHistory - 1;
  return -1;
}

namespace {

// The model's output geometry (keys bev_size, bev_pixels_per_meter): ROACH's layout scaled
// (ScaledBevSpec), the default 192 px at 5 px/m.
void ReadBevGeometry(JsonConfig& y, BevSpec& bev) {
  int size = bev.width;
  double ppm = bev.pixels_per_meter;
  y.Read("bev_size", size);
  y.Read("bev_pixels_per_meter", ppm);
  if (size < 16 || size > 1024)
    throw ConfigError(y.source(), y.Path("bev_size"), "expected 16 to 1024 px, got " + std::to_string(size),
                      "e.g. 192 (at 5 px/m) or 96 (at 2.5 px/m)");
  if (!std::isfinite(ppm) || ppm <= 0 || ppm > 100)
    throw ConfigError(y.source(), y.Path("bev_pixels_per_meter"), "expected a positive px/m (at most 100)",
                      "e.g. 5.0 (192 px) or 2.5 (96 px)");
  if (size != bev.width || ppm != bev.pixels_per_meter) bev = ScaledBevSpec(size, ppm);
}

void ReadNetKeys(JsonConfig& y, BevNetConfig& n) {
  y.Read("classes", n.classes);
  y.Read("input_width", n.input_width);
  y.Read("input_height", n.input_height);
  y.Read("encoder_channels", n.encoder_channels);
  y.Read("blocks_per_stage", n.blocks_per_stage);
  y.Read("coarse_channels", n.coarse_channels);
  y.Read("fine_channels", n.fine_channels);
  y.Read("grid_rows", n.grid.rows);
  y.Read("grid_cols", n.grid.cols);
  y.Read("heights_m", n.grid.heights_m);
  y.Read("decoder_channels", n.decoder_channels);
  y.Read("refine_channels", n.refine_channels);
}

void CheckNetConfig(const JsonConfig& y, const BevNetConfig& n, const BevSpec& bev) {
  const std::string& source = y.source();
  for (const std::string& cls : n.classes)
    if (BevLabelPlane(cls) < 0)
      throw ConfigError(source, y.Path("classes"), "unknown class '" + cls + "'",
                        "use road, lane, vehicle, pedestrian (static variant: [road, lane])");
  if (n.classes.empty()) throw ConfigError(source, y.Path("classes"), "needs at least one class");
  if (n.encoder_channels.size() != 4)
    throw ConfigError(source, y.Path("encoder_channels"), "expected 4 widths (stem, stride 4, 8, 16)");
  if (n.decoder_channels.size() != 3)
    throw ConfigError(source, y.Path("decoder_channels"), "expected 3 widths (cells / 1, / 2, / 4)");
  if (n.grid.rows * 4 != bev.height || n.grid.cols * 4 != bev.width)
    throw ConfigError(source, y.Path("grid_rows"),
                      "the voxel grid must be a quarter of the BEV size (" + std::to_string(bev.height / 4) + " x " +
                          std::to_string(bev.width / 4) + " for bev_size " + std::to_string(bev.width) + ")");
  if (n.grid.rows % 4 || n.grid.cols % 4)
    throw ConfigError(source, y.Path("grid_rows"),
                      "grid rows and cols must be multiples of 4 (the U-Net halves twice)");
  if (n.grid.heights_m.empty()) throw ConfigError(source, y.Path("heights_m"), "needs at least one height");
  if (n.input_width < 32 || n.input_height < 16)
    throw ConfigError(source, y.Path("input_width"), "camera input must be at least 32 x 16 px");
}

}  // namespace

BevTaskConfig ReadBevTaskConfig(const json& config, const std::string& source) {
  BevTaskConfig c;
  JsonConfig y(config, source);
  BevNetConfig& n = c.net;
  ReadBevGeometry(y, c.bev);
  ReadNetKeys(y, n);
  y.Read("pos_weight", c.pos_weight);
  {
    const json t = y.Raw("threshold");
    if (t.is_number())
      c.threshold.assign(n.classes.size(), t.get<double>());
    else if (t.is_array())
      y.Read("threshold", c.threshold);
    else if (!t.is_null())
      throw ConfigError(source, y.Path("threshold"), "expected a number or one number per class");
  }
  y.Read("calibrate", c.calibrate);
  y.Read("augment", c.augment);
  const json cams = y.Raw("cameras");
  if (!cams.is_null()) c.rig = CameraRigFromJson(cams, source);
  y.RejectUnused();
  CheckNetConfig(y, n, c.bev);
  if (c.pos_weight.empty())
    for (const std::string& cls : n.classes) c.pos_weight.push_back(DefaultPosWeight(cls));
  if (c.pos_weight.size() != n.classes.size())
    throw ConfigError(source, y.Path("pos_weight"),
                      "expected one weight per class (" + std::to_string(n.classes.size()) + ")");
  if (c.threshold.empty()) c.threshold.assign(n.classes.size(), 0.5);
  if (c.threshold.size() != n.classes.size())
    throw ConfigError(source, y.Path("threshold"),
                      "expected one threshold per class (" + std::to_string(n.classes.size()) + ")");
  return c;
}

BevSegmentationTask::BevSegmentationTask(BevTaskConfig config) : config_(std::move(config)) {
  net_ = BevNetwork(config_.net, config_.rig, config_.bev);
  ResetMetrics();
}

void BevSegmentationTask::CheckRig(const CameraRig& rig, const std::string& what) const {
  const std::string diff = DescribeRigDifference(config_.rig, rig);
  if (!diff.empty())
    throw ConfigError(what, "cameras",
                      "the BEV model was trained on another camera rig: " + diff + " (model vs " + what + ")",
                      "use the rig the model was trained with, or train a BEV model on data from this rig");
}

void BevSegmentationTask::CheckDataset(const DatasetReader& reader) const {
  if (reader.episodes() == 0)
    throw ConfigError(reader.dir(), "episodes", "the dataset has no readable episode",
                      "collect one with `sumodrive collect`");
  const EpisodeMeta& m = reader.episode_meta(0);
  if (m.camera_names.empty())
    throw ConfigError(reader.dir(), "cameras",
                      "the dataset has no camera images; the BEV model needs the rig's cameras",
                      "collect with cameras enabled");
  for (const std::string& cls : config_.net.classes)
    if (BevLabelPlane(cls) >= m.bev_planes)
      throw ConfigError(reader.dir(), "bev",
                        "the dataset's BEV has " + std::to_string(m.bev_planes) + " planes, the class '" + cls +
                            "' needs plane " + std::to_string(BevLabelPlane(cls)));
  BevSpec data = m.bev_width == DefaultBevSpec().width && m.bev_pixels_per_meter == DefaultBevSpec().pixels_per_meter
                     ? DefaultBevSpec()
                     : ScaledBevSpec(m.bev_width, m.bev_pixels_per_meter);
  data.height = m.bev_height;
  const BevSpec& ours = config_.bev;
  if (!SameBevCoverage(data, ours) || data.width % ours.width || data.height % ours.height ||
      data.width / ours.width != data.height / ours.height)
    throw ConfigError(reader.dir(), "bev",
                      "the dataset's BEV (" + DescribeBevGeometry(data) +
                          ") cannot be downsampled exactly to the model's (" + DescribeBevGeometry(ours) + ")",
                      "set model.bev_size and model.bev_pixels_per_meter to the dataset's, or to an integer fraction "
                      "of its size covering the same metres (192 at 5 px/m -> 96 at 2.5)");
  for (int e = 0; e < reader.episodes(); ++e) {
    const EpisodeMeta& em = reader.episode_meta(e);
    CheckRig(EpisodeCameraRig(em, reader.dir()), reader.dir() + " (episode " + std::to_string(em.episode) + ")");
  }
}

torch::Tensor BevSegmentationTask::Logits(const Batch& batch, torch::Device device, std::mt19937_64* augment_rng) {
  const int cams = static_cast<int>(config_.rig.cameras.size());
  const int h = config_.rig.cameras[0].height, w = config_.rig.cameras[0].width;
  const torch::Tensor rgb =
      torch::from_blob(const_cast<std::uint8_t*>(batch.rgb.data()), {batch.size * cams, h, w, 3}, torch::kUInt8);
  PhotometricJitter jitter;
  const torch::Tensor x = PreprocessImages(rgb, config_.net.input_width, config_.net.input_height, device,
                                           augment_rng && config_.augment ? &jitter : nullptr, augment_rng);
  return net_->forward(x);
}

torch::Tensor BevSegmentationTask::Labels(const Batch& batch, torch::Device device) const {
  const auto& bev = config_.bev;
  // The dataset's BEV is the model's or an integer multiple of it (CheckDataset), square cells.
  const int64_t plane = static_cast<int64_t>(batch.bev.size()) / (std::max(1, batch.size) * bev::kNumPlanes);
  const int factor = static_cast<int>(std::lround(std::sqrt(static_cast<double>(plane) / bev.plane_size())));
  if (factor < 1 || static_cast<int64_t>(factor) * factor * bev.plane_size() != plane)
    throw std::invalid_argument("BevSegmentationTask: the batch's BEV planes (" + std::to_string(plane) +
                                " px) are not the model's " + DescribeBevGeometry(bev) + " times a square factor");
  const torch::Tensor planes =
      torch::from_blob(const_cast<std::uint8_t*>(batch.bev.data()),
                       {batch.size, bev::kNumPlanes, bev.height * factor, bev.width * factor}, torch::kUInt8);
  std::vector<int64_t> idx;
  std::vector<bool> line;
  for (const std::string& cls : config_.net.classes) {
    idx.push_back(BevLabelPlane(cls));
    line.push_back(cls == "lane");
  }
  const torch::Tensor fine = planes.index_select(1, torch::tensor(idx)).gt(0).to(torch::kFloat);
  return DownsampleBevLabels(fine, factor, line).to(device);
}

torch::Tensor BevSegmentationTask::Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng,
                                        TaskStats& stats) {
  const torch::Tensor logits = Logits(batch, device, &rng);
  const torch::Tensor labels = Labels(batch, device);
  const int64_t k = static_cast<int64_t>(config_.net.classes.size());
  const torch::Tensor pw = torch::tensor(std::vector<float>(config_.pos_weight.begin(), config_.pos_weight.end()))
                               .view({k, 1, 1})
                               .to(device);
  // Per-class mean BCE, then the mean over classes (each class counts the same).
  const torch::Tensor per = F::binary_cross_entropy_with_logits(
      logits, labels, F::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(pw).reduction(torch::kNone));
  const torch::Tensor per_class = per.mean({0, 2, 3});
  for (int64_t i = 0; i < k; ++i) stats["loss_" + config_.net.classes[i]] = per_class[i].item<double>();
  return per_class.mean();
}

void BevSegmentationTask::ResetMetrics() {
  counts_.assign(config_.net.classes.size(), {0, 0, 0});
  hist_.assign(config_.net.classes.size(), std::vector<std::array<double, 2>>(kBins, {0, 0}));
  frames_ = 0;
}

void BevSegmentationTask::AccumulateMetrics(const Batch& batch, torch::Device device) {
  torch::NoGradGuard no_grad;
  const torch::Tensor prob = torch::sigmoid(Logits(batch, device));
  const torch::Tensor label = Labels(batch, device).gt(0.5);
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    const torch::Tensor pi = prob.select(1, static_cast<int64_t>(i));
    const torch::Tensor p = pi.ge(config_.threshold[i]), l = label.select(1, static_cast<int64_t>(i));
    const torch::Tensor bins = (pi * kBins).to(torch::kLong).clamp(0, kBins - 1);
    const torch::Tensor pos = torch::bincount(bins.masked_select(l), {}, kBins).to(torch::kCPU);
    const torch::Tensor neg = torch::bincount(bins.masked_select(~l), {}, kBins).to(torch::kCPU);
    for (int b = 0; b < kBins; ++b) {
      hist_[i][b][0] += static_cast<double>(pos[b].item<int64_t>());
      hist_[i][b][1] += static_cast<double>(neg[b].item<int64_t>());
    }
    counts_[i][0] += static_cast<double>((p & l).sum().item<int64_t>());
    counts_[i][1] += static_cast<double>((p & ~l).sum().item<int64_t>());
    counts_[i][2] += static_cast<double>((~p & l).sum().item<int64_t>());
  }
  frames_ += batch.size;
}

json BevSegmentationTask::Metrics() const {
  json iou = json::object(), precision = json::object(), recall = json::object();
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    const auto& [tp, fp, fn] = counts_[i];
    const std::string& cls = config_.net.classes[i];
    iou[cls] = tp + fp + fn > 0 ? tp / (tp + fp + fn) : 0.0;
    precision[cls] = tp + fp > 0 ? tp / (tp + fp) : 0.0;
    recall[cls] = tp + fn > 0 ? tp / (tp + fn) : 0.0;
  }
  return {{"model", "bev"},   {"variant", config_.net.classes.size() == 2 ? "static" : "classes"},
          {"iou", iou},       {"precision", precision},
          {"recall", recall}, {"threshold", config_.threshold},
          {"frames", frames_}};
}

std::string BevSegmentationTask::MetricsTable() const {
  const json m = Metrics();
  std::ostringstream os;
  char line[160];
  std::snprintf(line, sizeof line, "%-11s %7s %9s %7s %10s\n", "class", "IoU", "precision", "recall", "paper IoU");
  os << line;
  for (const std::string& cls : config_.net.classes) {
    const double paper = PaperIou(config_.net.classes, cls);
    std::snprintf(line, sizeof line, "%-11s %7.3f %9.3f %7.3f %10s\n", cls.c_str(), m["iou"][cls].get<double>(),
                  m["precision"][cls].get<double>(), m["recall"][cls].get<double>(),
                  paper < 0 ? "-" : std::to_string(paper).substr(0, 5).c_str());
    os << line;
  }
  os << "frames " << frames_ << ", thresholds";
  for (double t : config_.threshold) os << " " << t;
  os << "\n";
  return os.str();
}

bool BevSegmentationTask::AdoptCalibration() {
  if (!config_.calibrate || frames_ == 0) return false;
  for (std::size_t i = 0; i < hist_.size(); ++i) {
    // Threshold at bin edge b / kBins: predicted = bins >= b. Sweep from the top.
    double tp = 0, fp = 0, all_pos = 0, best = -1;
    for (const auto& h : hist_[i]) all_pos += h[0];
    int best_b = kBins / 2;
    for (int b = kBins - 1; b >= 1; --b) {
      tp += hist_[i][b][0];
      fp += hist_[i][b][1];
      const double iou = tp / std::max(1.0, all_pos + fp);
      if (iou > best) {
        best = iou;
        best_b = b;
      }
    }
    config_.threshold[i] = static_cast<double>(best_b) / kBins;
  }
  return true;
}

double BevSegmentationTask::Score(const json& metrics) const {
  double s = 0;
  for (const auto& [cls, v] : metrics.at("iou").items()) s += v.get<double>();
  return s / std::max<std::size_t>(1, metrics.at("iou").size());
}

json BevSegmentationTask::ModelMeta() const {
  json cfg = ToJson(config_.net);
  cfg["pos_weight"] = config_.pos_weight;
  cfg["threshold"] = config_.threshold;
  cfg["augment"] = config_.augment;
  cfg["calibrate"] = config_.calibrate;
  cfg["cameras"] = CameraRigToJson(config_.rig);
  cfg["bev_size"] = config_.bev.width;
  cfg["bev_pixels_per_meter"] = config_.bev.pixels_per_meter;
  return {{"config", cfg},
          {"bev",
           {{"height", config_.bev.height},
            {"width", config_.bev.width},
            {"pixels_per_meter", config_.bev.pixels_per_meter}}}};
}

void BevSegmentationTask::CheckCompatible(const json& meta, const std::string& path) const {
  const json ours = ModelMeta();
  RequireSame(ours.at("bev"), meta.value("bev", json()), "bev", path);
  const json& theirs = meta.at("config");
  CheckRig(CameraRigFromJson(theirs.value("cameras", json::array()), path), path);
  for (const char* key :
       {"classes", "input_width", "input_height", "encoder_channels", "blocks_per_stage", "coarse_channels",
        "fine_channels", "grid_rows", "grid_cols", "heights_m", "decoder_channels", "refine_channels"})
    RequireSame(ours["config"][key], theirs.value(key, json()), std::string("model.") + key, path);
}

void BevSegmentationTask::SetOutputGeometry(const BevSpec& out) {
  if (!SameBevCoverage(config_.bev, out))
    throw std::invalid_argument("BevSegmentationTask: the model's " + DescribeBevGeometry(config_.bev) +
                                " cannot be resampled to " + DescribeBevGeometry(out) + " (another area)");
  output_ = out;
}

torch::Tensor BevSegmentationTask::Masks(const torch::Tensor& rgb, torch::Device device) {
  c10::InferenceMode inference;
  const torch::Tensor x = PreprocessImages(rgb, config_.net.input_width, config_.net.input_height, device);
  const torch::Tensor th = torch::tensor(std::vector<float>(config_.threshold.begin(), config_.threshold.end()))
                               .view({1, -1, 1, 1})
                               .to(device);
  // Thresholded at the model's geometry, then resampled (nearest) to the output's.
  const torch::Tensor mask = torch::sigmoid(net_->forward(x)).ge(th).to(torch::kUInt8).mul_(255);
  return ResampleBevPlanes(mask, config_.bev, output_ ? *output_ : config_.bev).to(torch::kCPU).contiguous();
}

void BevSegmentationTask::Predict(const std::vector<const std::uint8_t*>& images, std::uint8_t* planes,
                                  torch::Device device) {
  const int cams = static_cast<int>(config_.rig.cameras.size());
  if (static_cast<int>(images.size()) != cams)
    throw std::invalid_argument("BevSegmentationTask::Predict: expected " + std::to_string(cams) + " images");
  const int h = config_.rig.cameras[0].height, w = config_.rig.cameras[0].width;
  const std::size_t img = static_cast<std::size_t>(h) * w * 3;
  std::vector<std::uint8_t> packed(img * cams);
  for (int k = 0; k < cams; ++k) std::memcpy(packed.data() + k * img, images[k], img);
  const torch::Tensor rgb = torch::from_blob(packed.data(), {cams, h, w, 3}, torch::kUInt8);
  const torch::Tensor cpu = Masks(rgb, device);
  std::memcpy(planes, cpu.data_ptr<std::uint8_t>(), static_cast<std::size_t>(cpu.numel()));
}

std::unique_ptr<PerceptionTask> MakeBevTask(const json& config, const std::string& source) {
  return std::make_unique<BevSegmentationTask>(ReadBevTaskConfig(config, source));
}

}  // namespace sd
