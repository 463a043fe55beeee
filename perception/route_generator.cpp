#include "perception/route_generator.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/config_error.hpp"
#include "perception/json_config.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {
using nlohmann::json;
namespace F = torch::nn::functional;

namespace {

constexpr int kBevSize = 192;            // px, the route channel's side (BevSpec)
constexpr double kPixelsPerMeter = 5.0;  // BevSpec
constexpr int kFourierBands = 5;         // sin/cos at pi * 2^k, k = 0..4, of coordinates / target_scale_m
constexpr int kFourierDims = 2 + 4 * kFourierBands;
constexpr int kWaypointFeatures = kFourierDims + 3 + kDatasetTargets;  // + bearing cos/sin, log range, index

// (..., 2) scaled coordinates -> (..., kFourierDims): the coordinates, then sin and cos of each band.
torch::Tensor Fourier(const torch::Tensor& uv) {
  std::vector<torch::Tensor> parts = {uv};
  for (int k = 0; k < kFourierBands; ++k) {
    const torch::Tensor a = uv * (M_PI * std::pow(2.0, k));
    parts.push_back(torch::sin(a));
    parts.push_back(torch::cos(a));
  }
  return torch::cat(parts, -1);
}

torch::nn::Conv2d Conv(int in, int out, int k, int stride = 1) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, k).stride(stride).padding(k / 2).bias(false));
}

// conv + batch norm + ReLU.
struct ConvBnImpl : torch::nn::Module {
  ConvBnImpl(int in, int out, int k, int stride = 1)
      : conv(register_module("conv", Conv(in, out, k, stride))),
        bn(register_module("bn", torch::nn::BatchNorm2d(out))) {}
  torch::Tensor forward(const torch::Tensor& x) { return torch::relu(bn(conv(x))); }
  torch::nn::Conv2d conv;
  torch::nn::BatchNorm2d bn;
};
TORCH_MODULE(ConvBn);

// Two ConvBn, the first with `stride`.
struct DoubleConvImpl : torch::nn::Module {
  DoubleConvImpl(int in, int out, int stride)
      : a(register_module("a", ConvBn(in, out, 3, stride))), b(register_module("b", ConvBn(out, out, 3))) {}
  torch::Tensor forward(const torch::Tensor& x) { return b(a(x)); }
  ConvBn a, b;
};
TORCH_MODULE(DoubleConv);

// Multi-head scaled dot-product attention, batch first: (N, L, d) queries, (N, S, d) keys/values.
struct AttentionImpl : torch::nn::Module {
  AttentionImpl(int d, int n_heads)
      : heads(n_heads),
        q(register_module("q", torch::nn::Linear(d, d))),
        k(register_module("k", torch::nn::Linear(d, d))),
        v(register_module("v", torch::nn::Linear(d, d))),
        o(register_module("o", torch::nn::Linear(d, d))) {}
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& key, const torch::Tensor& value) {
    const auto n = query.size(0), l = query.size(1), s = key.size(1), d = query.size(2), dh = d / heads;
    auto split = [&](const torch::Tensor& t, std::int64_t len) { return t.view({n, len, heads, dh}).transpose(1, 2); };
    // The 1/sqrt(dh) scale goes on the queries: cheaper than on the (L x S) scores.
    const torch::Tensor qh = split(q(query) * (1.0 / std::sqrt(double(dh))), l), kh = split(k(key), s),
                        vh = split(v(value), s);
    const torch::Tensor w = torch::softmax(torch::matmul(qh, kh.transpose(-2, -1)), -1);
    return o(torch::matmul(w, vh).transpose(1, 2).reshape({n, l, d}));
  }
  int heads;
  torch::nn::Linear q, k, v, o;
};
TORCH_MODULE(Attention);

// Pre-norm transformer block: x += Attention(LN(x) + pos, memory); x += FFN(LN(x)). Self-attention
// when `memory` is undefined (keys = queries, values = LN(x)).
struct BlockImpl : torch::nn::Module {
  BlockImpl(int d, int heads)
      : ln1(register_module("ln1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})))),
        attn(register_module("attn", Attention(d, heads))),
        ln2(register_module("ln2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})))),
        ffn(register_module("ffn", torch::nn::Sequential(torch::nn::Linear(d, 2 * d), torch::nn::GELU(),
                                                         torch::nn::Linear(2 * d, d)))) {}
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& pos, const torch::Tensor& memory) {
    const torch::Tensor h = ln1(x);
    const torch::Tensor qk = h + pos;
    x = x + (memory.defined() ? attn(qk, memory, memory) : attn(qk, qk, h));
    return x + ffn->forward(ln2(x));
  }
  torch::nn::LayerNorm ln1;
  Attention attn;
  torch::nn::LayerNorm ln2;
  torch::nn::Sequential ffn;
};
TORCH_MODULE(Block);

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

// The network: encoder levels (level 0 at 192 / input_stride px, each next one half the size),
// tokens of the last level + positional embedding -> self-attention -> cross-attention to the
// waypoint tokens -> decoder back up through the levels (upsample, add the skip, conv) -> logits.
class RouteNetImpl : public torch::nn::Module {
 public:
  explicit RouteNetImpl(const RouteConfig& c) : c_(c) {
    const int levels = static_cast<int>(c.channels.size());
    int in = 2;
    for (int i = 0; i < levels; ++i) {
      const int ch = c.channels[i];
      encoder_.push_back(register_module("enc" + std::to_string(i), DoubleConv(in, ch, i == 0 ? 1 : 2)));
      in = ch;
    }
    token_proj_ = register_module("token_proj", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, c.d_model, 1)));
    bev_pos_ = register_module("bev_pos", torch::nn::Linear(kFourierDims, c.d_model));
    waypoint_mlp_ = register_module(
        "waypoint_mlp", torch::nn::Sequential(torch::nn::Linear(kWaypointFeatures, c.d_model), torch::nn::GELU(),
                                              torch::nn::Linear(c.d_model, c.d_model), torch::nn::GELU(),
                                              torch::nn::Linear(c.d_model, c.d_model)));
    for (int i = 0; i < c.self_layers; ++i)
      self_.push_back(register_module("self" + std::to_string(i), Block(c.d_model, c.heads)));
    for (int i = 0; i < c.cross_layers; ++i)
      cross_.push_back(register_module("cross" + std::to_string(i), Block(c.d_model, c.heads)));
    int up = c.d_model;
    for (int i = levels - 2; i >= 0; --i) {
      const int ch = c.channels[i];
      reduce_.push_back(register_module("reduce" + std::to_string(i), Conv(up, ch, 1)));
      decoder_.push_back(register_module("dec" + std::to_string(i), DoubleConv(ch, ch, 1)));
      up = ch;
    }
    head_ = register_module("head", torch::nn::Conv2d(torch::nn::Conv2dOptions(up, 1, 1)));
    const int grid = kBevSize / c.input_stride >> (levels - 1);
    register_buffer("token_xy", TokenCoordinates(grid, kBevSize / grid));
  }

  // planes (N, 2, 192, 192) 0/1, targets (N, 5, 2) m -> logits (N, 1, 192, 192).
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& targets) {
    if (c_.input_stride > 1) x = F::avg_pool2d(x, F::AvgPool2dFuncOptions(c_.input_stride));
    std::vector<torch::Tensor> skips;
    for (auto& level : encoder_) {
      x = level->forward(x);
      skips.push_back(x);
    }
    x = token_proj_(x);
    const auto n = x.size(0), d = x.size(1), g = x.size(2);
    torch::Tensor tokens = x.flatten(2).transpose(1, 2);  // (N, g*g, d)
    const torch::Tensor pos = bev_pos_(Fourier(named_buffers()["token_xy"] / c_.target_scale_m)).unsqueeze(0);
    tokens = tokens + pos;
    for (auto& b : self_) tokens = b->forward(tokens, pos, torch::Tensor());
    const torch::Tensor wp = waypoint_mlp_->forward(WaypointFeatures(targets));
    for (auto& b : cross_) tokens = b->forward(tokens, pos, wp);
    x = tokens.transpose(1, 2).reshape({n, d, g, g});
    for (std::size_t i = 0; i < decoder_.size(); ++i) {
      const torch::Tensor& skip = skips[skips.size() - 2 - i];
      x = F::interpolate(reduce_[i](x), F::InterpolateFuncOptions()
                                            .size(std::vector<std::int64_t>{skip.size(2), skip.size(3)})
                                            .mode(torch::kBilinear)
                                            .align_corners(false));
      x = decoder_[i]->forward(x + skip);
    }
    x = head_(x);
    if (x.size(2) != kBevSize)
      x = F::interpolate(x, F::InterpolateFuncOptions()
                                .size(std::vector<std::int64_t>{kBevSize, kBevSize})
                                .mode(torch::kBilinear)
                                .align_corners(false));
    return x;
  }

 private:
  // (g*g, 2) ego-frame (x forward, y left) metres of each token cell's centre, row-major.
  static torch::Tensor TokenCoordinates(int grid, int stride_px) {
    const BevSpec spec = DefaultBevSpec();
    torch::Tensor xy = torch::empty({grid * grid, 2});
    auto a = xy.accessor<float, 2>();
    for (int r = 0; r < grid; ++r)
      for (int c = 0; c < grid; ++c) {
        const double row = (r + 0.5) * stride_px - 0.5, col = (c + 0.5) * stride_px - 0.5;
        a[r * grid + c][0] = static_cast<float>((spec.ego_row() - row) / spec.pixels_per_meter);
        a[r * grid + c][1] = static_cast<float>((spec.ego_col - col) / spec.pixels_per_meter);
      }
    return xy;
  }

  // (N, 5, 2) m -> (N, 5, kWaypointFeatures): Fourier features of the scaled position (the same
  // as the tokens' positional code), bearing cos/sin, log(1 + range / scale), one-hot index.
  torch::Tensor WaypointFeatures(const torch::Tensor& targets) const {
    const torch::Tensor uv = targets / c_.target_scale_m;
    const torch::Tensor range = uv.norm(2, -1, true);
    const torch::Tensor bearing = torch::atan2(uv.select(-1, 1), uv.select(-1, 0)).unsqueeze(-1);
    const torch::Tensor index =
        torch::eye(kDatasetTargets, targets.options()).unsqueeze(0).expand({targets.size(0), -1, -1});
    return torch::cat({Fourier(uv), torch::cos(bearing), torch::sin(bearing), torch::log1p(range), index}, -1);
  }

  RouteConfig c_;
  std::vector<DoubleConv> encoder_, decoder_;
  std::vector<torch::nn::Conv2d> reduce_;
  torch::nn::Conv2d token_proj_{nullptr}, head_{nullptr};
  torch::nn::Linear bev_pos_{nullptr};
  torch::nn::Sequential waypoint_mlp_{nullptr};
  std::vector<Block> self_, cross_;
};

// ---- config -------------------------------------------------------------------------------

RouteConfig ReadRouteConfig(const json& config, const std::string& source) {
  RouteConfig c;
  JsonConfig j(config, source);
  j.Read("d_model", c.d_model);
  j.Read("heads", c.heads);
  j.Read("self_layers", c.self_layers);
  j.Read("cross_layers", c.cross_layers);
  j.Read("channels", c.channels);
  j.Read("input_stride", c.input_stride);
  j.Read("target_scale_m", c.target_scale_m);
  j.Read("pos_weight", c.pos_weight);
  j.Read("dice_weight", c.dice_weight);
  j.Read("target_noise_m", c.target_noise_m);
  j.Read("shift_m", c.shift_m);
  j.Read("threshold", c.threshold);
  j.RejectUnused();
  auto fail = [&](const std::string& key, const std::string& what, const std::string& hint) {
    throw ConfigError(source, j.Path(key), what, hint);
  };
  if (c.d_model < 1) fail("d_model", "expected a positive integer, got " + std::to_string(c.d_model), "e.g. 64");
  if (c.heads < 1 || c.d_model % c.heads != 0)
    fail("heads",
         "expected a positive divisor of d_model " + std::to_string(c.d_model) + ", got " + std::to_string(c.heads),
         "e.g. 4");
  if (c.self_layers < 0) fail("self_layers", "expected 0 or more", "e.g. 1");
  if (c.cross_layers < 1)
    fail("cross_layers", "expected 1 or more (the waypoints reach the map only through them)", "e.g. 2");
  if (c.input_stride != 1 && c.input_stride != 2 && c.input_stride != 4)
    fail("input_stride", "expected 1, 2 or 4, got " + std::to_string(c.input_stride), "4 works at 48x48 px");
  const int size = kBevSize / c.input_stride;
  if (c.channels.empty() || (size % (1 << (c.channels.size() - 1))) != 0)
    fail("channels",
         "expected 1 or more widths, with " + std::to_string(size) +
             " px (192 / input_stride) divisible by 2^(levels - 1)",
         "e.g. [16, 32, 64] (a 12x12 token grid at input_stride 4)");
  for (int ch : c.channels)
    if (ch < 1) fail("channels", "expected positive widths", "e.g. [16, 32, 64]");
  if (!(c.target_scale_m > 0)) fail("target_scale_m", "expected a positive number of metres", "e.g. 20");
  if (!(c.pos_weight > 0)) fail("pos_weight", "expected a positive weight", "1 weighs route and background alike");
  if (!(c.dice_weight >= 0)) fail("dice_weight", "expected 0 or more", "0 is plain BCE");
  if (!(c.target_noise_m >= 0)) fail("target_noise_m", "expected 0 or more metres", "e.g. 0.5");
  if (!(c.shift_m >= 0)) fail("shift_m", "expected 0 or more metres", "e.g. 1");
  if (!(c.threshold > 0 && c.threshold < 1)) fail("threshold", "expected a probability in (0, 1)", "e.g. 0.5");
  return c;
}

json RouteConfigJson(const RouteConfig& c) {
  return {{"d_model", c.d_model},
          {"heads", c.heads},
          {"self_layers", c.self_layers},
          {"cross_layers", c.cross_layers},
          {"channels", c.channels},
          {"input_stride", c.input_stride},
          {"target_scale_m", c.target_scale_m},
          {"pos_weight", c.pos_weight},
          {"dice_weight", c.dice_weight},
          {"target_noise_m", c.target_noise_m},
          {"shift_m", c.shift_m},
          {"threshold", c.threshold}};
}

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
  constexpr std::int64_t kPlane = std::int64_t{kBevSize} * kBevSize;
  torch::Tensor out = torch::empty({batch, 2, kBevSize, kBevSize}, torch::kFloat);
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
    if (m.bev_height != kBevSize || m.bev_width != kBevSize || m.bev_pixels_per_meter != kPixelsPerMeter) {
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
  constexpr std::int64_t kPlane = std::int64_t{kBevSize} * kBevSize;
  const int n = batch.size;
  if (n <= 0 || batch.bev.size() % (std::size_t(n) * kPlane) != 0 || batch.target_ego.size() != std::size_t(n) * 10)
    throw std::invalid_argument("RouteTask: batch without 192x192 BEV planes or 5 targets per sample");
  const std::int64_t stride = static_cast<std::int64_t>(batch.bev.size() / n);
  if (stride < 3 * kPlane) throw std::invalid_argument("RouteTask: batch BEV has fewer than 3 planes");
  planes = RouteInputPlanes(batch.bev.data() + bev::kRoad * kPlane, batch.bev.data() + bev::kLane * kPlane, stride, n,
                            device);
  torch::Tensor bev = torch::from_blob(const_cast<std::uint8_t*>(batch.bev.data()),
                                       {n, stride / kPlane, kBevSize, kBevSize}, torch::kUInt8);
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
    std::uniform_int_distribution<int> px(-int(config_.shift_m * kPixelsPerMeter),
                                          int(config_.shift_m * kPixelsPerMeter));
    std::vector<std::array<int, 2>> shift(n);
    torch::Tensor delta = torch::zeros({n, 1, 2});
    for (int b = 0; b < n; ++b) {
      shift[b] = {px(rng), px(rng)};
      delta[b][0][0] = -shift[b][0] / kPixelsPerMeter;  // content down = ego-frame backwards
      delta[b][0][1] = -shift[b][1] / kPixelsPerMeter;  // content right = ego-frame right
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
          {"bev", {{"height", kBevSize}, {"width", kBevSize}, {"pixels_per_meter", kPixelsPerMeter}}}};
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
  std::memcpy(route_out, mask.data_ptr<std::uint8_t>(), std::size_t{kBevSize} * kBevSize);
}

std::unique_ptr<PerceptionTask> MakeRouteTask(const json& config, const std::string& source) {
  return std::make_unique<RouteTask>(ReadRouteConfig(config, source), source);
}

}  // namespace sd
