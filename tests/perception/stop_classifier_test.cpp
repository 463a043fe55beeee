// Stop-zone classifier: EfficientNet-B0's published shape and parameter count, the classifier
// learning red blobs on a handful of synthetic frames (through the dataset and batch loader),
// exact F1 / ROC AUC on hand-made scores, config and checkpoint refusals, augmentation seeded.
// The throughput measurement on a real dataset is tests/bench/perception_bench.cpp's BM_Stop*.
#include "perception/stop_classifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/config_error.hpp"
#include "dataset/dataset_test_data.hpp"
#include "perception/dataset/camera_codec.hpp"

namespace sd {
namespace {
using nlohmann::json;

std::int64_t CountParameters(torch::nn::Module& m) {
  std::int64_t n = 0;
  for (const auto& p : m.parameters()) n += p.numel();
  return n;
}

TEST(EfficientNet, B0HasThePublishedShapeAndParameterCount) {
  torch::manual_seed(0);
  EfficientNet b0(EfficientNetConfig{});
  EXPECT_EQ(b0->blocks(), 16) << "B0: 1 + 2 + 2 + 3 + 3 + 4 + 1 MBConv blocks";
  EXPECT_EQ(b0->head_channels(), 1280);
  // torchvision's efficientnet_b0 has 5,288,548 parameters with 1000 classes; with one output
  // the classifier has 1281 instead of 1,281,000.
  EXPECT_EQ(CountParameters(*b0), 5288548 - 1281000 + 1281);
  b0->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor y = b0->forward(torch::randn({2, 3, 112, 224}));
  EXPECT_EQ(y.sizes(), (std::vector<std::int64_t>{2, 1}));
  EXPECT_TRUE(torch::isfinite(y).all().item<bool>());
}

TEST(EfficientNet, MultipliersRoundAsPublished) {
  EXPECT_EQ(RoundChannels(32, 1.0), 32);
  EXPECT_EQ(RoundChannels(112, 1.1), 120);  // B2's fifth stage
  EXPECT_EQ(RoundChannels(1280, 1.1), 1408);
  EXPECT_EQ(RoundChannels(40, 1.2), 48);
  EXPECT_EQ(RoundChannels(40, 0.25), 16) << "8 would be below 90 % of 10";
  EXPECT_EQ(RoundChannels(16, 0.25), 8) << "never below 8";
  EXPECT_EQ(RoundRepeats(3, 1.2), 4);
  EXPECT_EQ(RoundRepeats(2, 1.0), 2);
  EXPECT_EQ(RoundRepeats(4, 0.25), 1);
  EfficientNetConfig small;
  small.width_multiplier = 0.5;
  small.depth_multiplier = 0.5;
  small.num_outputs = 3;
  EfficientNet net(small);
  EXPECT_EQ(net->blocks(), 1 + 1 + 1 + 2 + 2 + 2 + 1);
  EXPECT_EQ(net->head_channels(), 640);
  EXPECT_LT(CountParameters(*net), 1000000);
  net->eval();
  torch::NoGradGuard no_grad;
  EXPECT_EQ(net->forward(torch::zeros({1, 3, 64, 96})).sizes(), (std::vector<std::int64_t>{1, 3}));
}

// ------------------------------------------------------------------------------ synthetic data

constexpr int kW = 64, kH = 32;

// A grey, slightly noisy street-ish image; with `red` a red disc in the upper third.
std::vector<std::uint8_t> SyntheticImage(bool red, std::mt19937_64& rng) {
  std::vector<std::uint8_t> rgb(kW * kH * 3);
  std::uniform_int_distribution<int> noise(-12, 12), centre_x(8, kW - 9), centre_y(4, kH / 3);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < 3; ++c) rgb[(y * kW + x) * 3 + c] = static_cast<std::uint8_t>(110 + y + noise(rng));
  if (red) {
    const int cx = centre_x(rng), cy = centre_y(rng);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= 9) {
          std::uint8_t* p = &rgb[(y * kW + x) * 3];
          p[0] = 240, p[1] = 30, p[2] = 30;
        }
  }
  return rgb;
}

// One episode of `frames` frames: the camera named front shows the red disc on even frames
// (red_light 1), every other camera on odd ones.
// `with_images` false: the rig's names but no images (0 x 0 px, as a collection without cameras).
std::filesystem::path WriteRedLightDataset(const std::string& name, int frames,
                                           std::vector<std::string> cameras = {"front", "left"},
                                           bool with_images = true) {
  const auto dir = sd_test::FreshDir(name);
  EpisodeMeta m = sd_test::SmallMeta(0);
  m.camera_names = std::move(cameras);
  m.camera_width = with_images ? kW : 0;
  m.camera_height = with_images ? kH : 0;
  std::mt19937_64 rng(11);
  EpisodeWriter w((dir / EpisodeFileName(0)).string(), m);
  for (int i = 0; i < frames; ++i) {
    DatasetFrame f = sd_test::RandomFrame(rng, i);
    const bool red = i % 2 == 0;
    f.red_light = red;
    f.jpeg.clear();
    for (std::size_t k = 0; k < m.camera_names.size(); ++k)
      f.jpeg.push_back(
          with_images ? EncodeJpeg(SyntheticImage(m.camera_names[k] == "front" ? red : !red, rng).data(), kW, kH, 95)
                      : std::vector<std::uint8_t>{});
    w.Append(f);
  }
  w.Finish(m);
  return dir;
}

json TinyConfig() {
  return {{"input_width", kW},        {"input_height", kH}, {"width_multiplier", 0.25},
          {"depth_multiplier", 0.25}, {"dropout", 0.0},     {"augment", false}};
}

Batch OneBatch(const DatasetReader& reader, int size) {
  BatchLoaderOptions opt;
  opt.batch_size = size;
  opt.shuffle = false;
  opt.with_bev = false;
  BatchLoader loader(reader, opt);
  loader.StartEpoch(0);
  Batch b;
  EXPECT_TRUE(loader.Next(b));
  return b;
}

TEST(StopTask, OverfitsAHandfulOfRedLightFrames) {
  torch::manual_seed(3);
  const auto dir = WriteRedLightDataset("stop_overfit", 8, {"left", "front"});  // front is camera 1
  DatasetReader reader(dir.string(), "all", true);
  auto made = MakeStopTask(TinyConfig(), "test.yaml");
  auto& task = dynamic_cast<StopTask&>(*made);
  task.CheckDataset(reader);
  EXPECT_EQ(task.ModelMeta()["camera"], (json{{"name", "front"}, {"width", kW}, {"height", kH}}));
  const Batch batch = OneBatch(reader, 8);
  ASSERT_EQ(batch.size, 8);

  // Adam at 1e-3; the training loss falls fast, the batch-norm running statistics (eval mode)
  // need the longer run.
  torch::optim::Adam adam(task.module()->parameters(), torch::optim::AdamOptions(1e-3));
  std::mt19937_64 rng(1);
  TaskStats stats;
  task.module()->train();
  double first = 0, last = 0;
  int below = -1;  // first step with the loss under 0.1
  for (int step = 0; step < 150; ++step) {
    adam.zero_grad();
    torch::Tensor loss = task.Loss(batch, torch::kCPU, rng, stats);
    loss.backward();
    adam.step();
    if (step == 0) first = stats.at("bce");
    last = stats.at("bce");
    if (below < 0 && last < 0.1) below = step;
  }
  EXPECT_GT(first, 0.5);
  EXPECT_GE(below, 0) << "the loss starts at " << first << ", ends at " << last;
  EXPECT_LE(below, 40);
  EXPECT_LT(last, 0.02);

  task.module()->eval();
  task.ResetMetrics();
  task.AccumulateMetrics(batch, torch::kCPU);
  const json m = task.Metrics();
  EXPECT_EQ(m["model"], "stop");
  EXPECT_EQ(m["frames"], 8);
  EXPECT_EQ(m["positives"], 4);
  EXPECT_DOUBLE_EQ(m["f1"].get<double>(), 1.0) << m.dump();
  EXPECT_DOUBLE_EQ(m["auc"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(task.Score(m), 1.0);
  EXPECT_NE(task.MetricsTable().find("1.0000"), std::string::npos) << task.MetricsTable();

  // The run-time path (one image, the same preprocessing) agrees with the batch path.
  task.module()->train();
  const std::size_t image = kW * kH * 3;
  const std::uint8_t* front0 = batch.rgb.data() + 1 * image;  // frame 0, camera 1: a red light
  const std::uint8_t* front1 = batch.rgb.data() + 3 * image;  // frame 1, camera 1: none
  const std::uint8_t* left0 = batch.rgb.data();               // frame 0, camera 0: no red light
  const float p0 = task.Probability(front0, kW, kH, torch::kCPU);
  const float p1 = task.Probability(front1, kW, kH, torch::kCPU);
  EXPECT_TRUE(task.module()->is_training()) << "Probability restores the module's mode";
  EXPECT_TRUE(task.Affected(p0));
  EXPECT_FALSE(task.Affected(p1));
  EXPECT_LT(task.Probability(left0, kW, kH, torch::kCPU), p0);
  task.module()->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor batch_p = torch::sigmoid(task.Logits(batch, torch::kCPU, nullptr));
  EXPECT_NEAR(p0, batch_p[0].item<float>(), 1e-5);
  EXPECT_NEAR(p1, batch_p[1].item<float>(), 1e-5);
}

TEST(StopTask, AugmentationDrawsFromTheRngOnly) {
  torch::manual_seed(0);
  const auto dir = WriteRedLightDataset("stop_augment", 4);
  DatasetReader reader(dir.string(), "all", true);
  json cfg = TinyConfig();
  cfg["augment"] = true;
  StopTask task(StopConfig::FromJson(cfg, "test.yaml"));
  task.CheckDataset(reader);
  const Batch batch = OneBatch(reader, 4);
  // Train mode (batch statistics; no dropout or drop-path configured): only the augmentation varies.
  task.module()->train();
  TaskStats stats;
  auto loss = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return task.Loss(batch, torch::kCPU, rng, stats).item<double>();
  };
  const double a = loss(5), b = loss(5), c = loss(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_TRUE(std::isfinite(c));
  // Without augmentation the rng is not used.
  StopTask plain(StopConfig::FromJson(TinyConfig(), "test.yaml"));
  plain.CheckDataset(reader);
  plain.module()->train();
  std::mt19937_64 r1(1), r2(2);
  EXPECT_EQ(plain.Loss(batch, torch::kCPU, r1, stats).item<double>(),
            plain.Loss(batch, torch::kCPU, r2, stats).item<double>());
  EXPECT_EQ(r1(), std::mt19937_64(1)());
}

TEST(StopTask, PreprocessingResizesAndCentresValues) {
  const torch::Tensor white = torch::full({2, 40, 80, 3}, 255, torch::kUInt8);
  const torch::Tensor x = PreprocessImages(white, 48, 24);
  EXPECT_EQ(x.sizes(), (std::vector<std::int64_t>{2, 3, 24, 48}));
  EXPECT_NEAR(x.min().item<float>(), 0.5, 1e-5);
  EXPECT_NEAR(x.max().item<float>(), 0.5, 1e-5);
  // Channel order survives: a pure red image has R = 0.5, G = B = -0.5.
  torch::Tensor red = torch::zeros({1, 16, 32, 3}, torch::kUInt8);
  red.select(3, 0).fill_(255);
  const torch::Tensor r = PreprocessImages(red, 32, 16);
  EXPECT_NEAR(r[0][0].mean().item<float>(), 0.5, 1e-5);
  EXPECT_NEAR(r[0][1].mean().item<float>(), -0.5, 1e-5);
  EXPECT_NEAR(r[0][2].mean().item<float>(), -0.5, 1e-5);
}

// --------------------------------------------------------------------------------------- metrics

TEST(StopMetrics, F1AndAucOnHandMadeScores) {
  // Positives at 0.9, 0.8, 0.6, 0.3; negatives at 0.7, 0.5, 0.4, 0.2: 12 of 16 pairs ordered.
  const std::vector<float> s = {0.9F, 0.8F, 0.7F, 0.6F, 0.5F, 0.4F, 0.3F, 0.2F};
  const std::vector<std::uint8_t> l = {1, 1, 0, 1, 0, 0, 1, 0};
  const BinaryMetrics m = ComputeBinaryMetrics(s, l, 0.4F);  // 0.4 itself counts as positive
  EXPECT_DOUBLE_EQ(m.auc, 0.75);
  EXPECT_DOUBLE_EQ(m.precision, 0.5);  // 3 of the 6 scores >= 0.4
  EXPECT_DOUBLE_EQ(m.recall, 0.75);
  EXPECT_DOUBLE_EQ(m.f1, 0.6);
  EXPECT_EQ(m.frames, 8);
  EXPECT_EQ(m.positives, 4);
  // Ties count half: pos 0.6 vs neg 0.6 = 0.5, so (1 + 0.5 + 2) / 4.
  EXPECT_DOUBLE_EQ(RocAuc({0.2F, 0.6F, 0.6F, 0.9F}, {0, 1, 0, 1}), 0.875);
  EXPECT_DOUBLE_EQ(RocAuc({0.5F, 0.5F, 0.5F, 0.5F, 0.5F}, {1, 0, 1, 0, 0}), 0.5);
  EXPECT_DOUBLE_EQ(RocAuc({0.1F, 0.2F, 0.3F}, {0, 0, 1}), 1.0);
  EXPECT_DOUBLE_EQ(RocAuc({0.1F, 0.2F, 0.3F}, {1, 0, 0}), 0.0);
  EXPECT_TRUE(std::isnan(RocAuc({0.1F, 0.2F}, {1, 1})));
  // Nothing predicted positive: precision, recall and F1 are 0, not NaN.
  const BinaryMetrics none = ComputeBinaryMetrics({0.1F, 0.2F}, {1, 0}, 0.4);
  EXPECT_EQ(none.precision, 0.0);
  EXPECT_EQ(none.f1, 0.0);
  EXPECT_DOUBLE_EQ(none.auc, 0.0);
}

TEST(StopMetrics, EmptyMetricsHaveNoAuc) {
  StopTask task(StopConfig::FromJson(TinyConfig(), "test.yaml"));
  task.ResetMetrics();
  const json m = task.Metrics();
  EXPECT_TRUE(m["auc"].is_null());
  EXPECT_EQ(m["frames"], 0);
  EXPECT_DOUBLE_EQ(m["threshold"].get<double>(), 0.4);
  EXPECT_NE(task.MetricsTable().find("n/a"), std::string::npos);
}

// -------------------------------------------------------------------------------- refusals

std::string ConfigErrorKey(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.key() + " | " + e.what();
  }
  return "(no error)";
}

TEST(StopTask, RefusesUnknownAndBadConfigKeys) {
  const std::string unknown = ConfigErrorKey([] { MakeStopTask({{"input_widht", 256}}, "stop.yaml"); });
  EXPECT_EQ(unknown.rfind("model.input_widht |", 0), 0u) << unknown;
  EXPECT_NE(unknown.find("stop.yaml"), std::string::npos);
  EXPECT_EQ(ConfigErrorKey([] {
              MakeStopTask({{"input_height", 16}}, "stop.yaml");
            }).rfind("model.input_height", 0),
            0u);
  EXPECT_EQ(ConfigErrorKey([] { MakeStopTask({{"threshold", 1.5}}, "stop.yaml"); }).rfind("model.threshold", 0), 0u);
  EXPECT_EQ(ConfigErrorKey([] { MakeStopTask({{"augment", "yes"}}, "stop.yaml"); }).rfind("model.augment", 0), 0u);
  // Defaults: every key resolved into the checkpoint record.
  const StopConfig d = StopConfig::FromJson(json::object(), "stop.yaml");
  const json meta = StopTask(d).ModelMeta();
  EXPECT_EQ(meta["config"]["input_width"], 224);
  EXPECT_EQ(meta["config"]["input_height"], 112);
  EXPECT_EQ(meta["config"]["camera"], "front");
  EXPECT_DOUBLE_EQ(meta["config"]["pos_weight"].get<double>(), 3.0);
  for (const char* key : {"crop_top", "crop_bottom", "crop_left", "crop_right"}) EXPECT_EQ(meta["config"][key], 0);
  EXPECT_EQ(meta["config"].size(), 14u);
  EXPECT_EQ(ConfigErrorKey([] { MakeStopTask({{"crop_bottom", -1}}, "stop.yaml"); }).rfind("model.crop_bottom", 0), 0u);
}

// crop_bottom cuts the native image's bottom rows off before the resize; a checkpoint with
// another crop is refused by key, one written before the key existed counts as no crop.
TEST(StopTask, CropBottomCutsTheBottomRowsAndIsPartOfTheCheckpoint) {
  json c = TinyConfig();
  c["crop_bottom"] = 16;
  StopTask cropped(StopConfig::FromJson(c, "c.yaml"));
  // A 64 x 48 image: black on top, white in the bottom 16 rows.
  torch::Tensor rgb = torch::zeros({1, 48, 64, 3}, torch::kUInt8);
  rgb.narrow(1, 32, 16).fill_(255);
  const torch::Tensor x = cropped.Preprocess(rgb);
  EXPECT_EQ(x.size(2), cropped.config().input_height);
  EXPECT_EQ(x.size(3), cropped.config().input_width);
  EXPECT_FLOAT_EQ(x.max().item<float>(), -0.5f) << "no white row survives the crop";
  StopTask whole(StopConfig::FromJson(TinyConfig(), "w.yaml"));
  EXPECT_FLOAT_EQ(whole.Preprocess(rgb).max().item<float>(), 0.5f);
  c["crop_bottom"] = 40;
  EXPECT_EQ(ConfigErrorKey([&] {
              StopTask(StopConfig::FromJson(c, "c.yaml")).Preprocess(rgb);
            }).rfind("model.crop_bottom", 0),
            0u)
      << "8 rows left";

  EXPECT_EQ(
      ConfigErrorKey([&] { whole.CheckCompatible(cropped.ModelMeta(), "crop.pt"); }).rfind("model.crop_bottom", 0), 0u);
  json old = whole.ModelMeta();
  old["config"].erase("crop_bottom");
  EXPECT_NO_THROW(whole.CheckCompatible(old, "old.pt"));
  EXPECT_EQ(ConfigErrorKey([&] { cropped.CheckCompatible(old, "old.pt"); }).rfind("model.crop_bottom", 0), 0u);
}

// A window crop (crop_top/bottom/left/right) feeds the network exactly the window's pixels
// (no resize when the input size is the window's); too small a window and a checkpoint with
// another window are refused by key; older checkpoints without the keys count as no crop.
TEST(StopTask, WindowCropKeepsTheWindowAtFullResolution) {
  json c = TinyConfig();
  c["input_width"] = 48;
  c["input_height"] = 32;
  c["crop_top"] = 8;
  c["crop_bottom"] = 24;
  c["crop_left"] = 30;
  c["crop_right"] = 18;
  StopTask window(StopConfig::FromJson(c, "c.yaml"));
  // A 96 x 64 image whose pixel values encode their row and column.
  torch::Tensor rgb = torch::empty({1, 64, 96, 3}, torch::kUInt8);
  auto a = rgb.accessor<std::uint8_t, 4>();
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x) {
      a[0][y][x][0] = static_cast<std::uint8_t>(y);
      a[0][y][x][1] = static_cast<std::uint8_t>(x);
      a[0][y][x][2] = 0;
    }
  const torch::Tensor in = window.Preprocess(rgb);
  ASSERT_EQ(in.sizes(), (std::vector<std::int64_t>{1, 3, 32, 48}));
  EXPECT_NEAR((in[0][0][0][0].item<float>() + 0.5f) * 255.0f, 8.0f, 1e-3) << "first row kept is crop_top";
  EXPECT_NEAR((in[0][0][31][0].item<float>() + 0.5f) * 255.0f, 39.0f, 1e-3) << "last row kept";
  EXPECT_NEAR((in[0][1][0][0].item<float>() + 0.5f) * 255.0f, 30.0f, 1e-3) << "first column kept is crop_left";
  EXPECT_NEAR((in[0][1][0][47].item<float>() + 0.5f) * 255.0f, 77.0f, 1e-3) << "last column kept";

  c["crop_left"] = 40;  // 96 - 40 - 18 = 38 columns: still fine
  EXPECT_NO_THROW(StopTask(StopConfig::FromJson(c, "c.yaml")).Preprocess(rgb));
  c["crop_left"] = 50;  // 28 columns
  EXPECT_EQ(
      ConfigErrorKey([&] { StopTask(StopConfig::FromJson(c, "c.yaml")).Preprocess(rgb); }).rfind("model.crop_left", 0),
      0u);
  EXPECT_EQ(ConfigErrorKey([] { MakeStopTask({{"crop_right", -2}}, "stop.yaml"); }).rfind("model.crop_right", 0), 0u);

  StopTask whole(StopConfig::FromJson(TinyConfig(), "w.yaml"));
  EXPECT_EQ(ConfigErrorKey([&] { whole.CheckCompatible(window.ModelMeta(), "w.pt"); }).rfind("model.input_width", 0),
            0u);
  json old = whole.ModelMeta();
  for (const char* key : {"crop_top", "crop_left", "crop_right"}) old["config"].erase(key);
  EXPECT_NO_THROW(whole.CheckCompatible(old, "old.pt"));
  json moved = window.ModelMeta();
  moved["config"]["crop_top"] = 4;
  EXPECT_EQ(ConfigErrorKey([&] { window.CheckCompatible(moved, "moved.pt"); }).rfind("model.crop_top", 0), 0u);
}

TEST(StopTask, CheckpointOfAnotherShapeIsRefusedByKey) {
  json a = TinyConfig(), b = TinyConfig();
  b["input_width"] = 96;
  StopTask ours(StopConfig::FromJson(a, "a.yaml")), theirs(StopConfig::FromJson(b, "b.yaml"));
  const std::string e = ConfigErrorKey([&] { ours.CheckCompatible(theirs.ModelMeta(), "runs/stop/best.pt"); });
  EXPECT_EQ(e.rfind("model.input_width |", 0), 0u) << e;
  EXPECT_NE(e.find("runs/stop/best.pt"), std::string::npos) << e;
  EXPECT_NE(e.find("96"), std::string::npos) << e;
  // A run-time setting (the threshold) may differ; the shape agrees.
  json c = TinyConfig();
  c["threshold"] = 0.6;
  EXPECT_NO_THROW(ours.CheckCompatible(StopTask(StopConfig::FromJson(c, "c.yaml")).ModelMeta(), "c.pt"));
  json d = TinyConfig();
  d["camera"] = "left";
  EXPECT_EQ(ConfigErrorKey([&] {
              ours.CheckCompatible(StopTask(StopConfig::FromJson(d, "d.yaml")).ModelMeta(), "d.pt");
            }).rfind("model.camera", 0),
            0u);
  EXPECT_EQ(ConfigErrorKey([&] { ours.CheckCompatible(json{{"format", "x"}}, "e.pt"); }).rfind("model.camera", 0), 0u);

  // A model loaded for inference adopts the checkpoint's camera size and refuses other images.
  json meta = ours.ModelMeta();
  meta["camera"]["width"] = 320;
  meta["camera"]["height"] = 160;
  ours.CheckCompatible(meta, "f.pt");
  EXPECT_EQ(ours.ModelMeta()["camera"]["width"], 320);
  std::vector<std::uint8_t> small(kW * kH * 3, 0);
  EXPECT_THROW(ours.Probability(small.data(), kW, kH, torch::kCPU), ConfigError);
  // ... and then refuses a dataset of another camera size, naming the dataset.
  const auto dir = WriteRedLightDataset("stop_size", 2);
  DatasetReader reader(dir.string(), "all", true);
  const std::string ds = ConfigErrorKey([&] { ours.CheckDataset(reader); });
  EXPECT_NE(ds.find(dir.string()), std::string::npos) << ds;
  EXPECT_NE(ds.find("320x160"), std::string::npos) << ds;
}

TEST(StopTask, RefusesADatasetWithoutTheCamera) {
  const auto dir = WriteRedLightDataset("stop_no_front", 2, {"left", "right"});
  DatasetReader reader(dir.string(), "all", true);
  StopTask task(StopConfig::FromJson(TinyConfig(), "test.yaml"));
  const std::string e = ConfigErrorKey([&] { task.CheckDataset(reader); });
  EXPECT_EQ(e.rfind("model.camera |", 0), 0u) << e;
  EXPECT_NE(e.find(dir.string()), std::string::npos) << e;
  EXPECT_NE(e.find("[left, right]"), std::string::npos) << e;
  // The camera is found wherever it sits in the rig.
  json cfg = TinyConfig();
  cfg["camera"] = "right";
  StopTask right(StopConfig::FromJson(cfg, "test.yaml"));
  EXPECT_NO_THROW(right.CheckDataset(reader));
  std::vector<std::uint8_t> img(kW * kH * 3, 0);
  EXPECT_NO_THROW(right.Probability(img.data(), kW, kH, torch::kCPU));
}

TEST(StopTask, RefusesADatasetWithoutCameras) {
  const auto dir = WriteRedLightDataset("stop_no_cameras", 2, {"front"}, false);
  DatasetReader reader(dir.string(), "all", true);
  StopTask task(StopConfig::FromJson(TinyConfig(), "test.yaml"));
  const std::string e = ConfigErrorKey([&] { task.CheckDataset(reader); });
  EXPECT_NE(e.find(dir.string()), std::string::npos) << e;
  EXPECT_NE(e.find("no camera"), std::string::npos) << e;
  Batch empty;
  std::mt19937_64 rng(0);
  TaskStats stats;
  EXPECT_THROW(task.Loss(empty, torch::kCPU, rng, stats), std::logic_error) << "CheckDataset must come first";
}

}  // namespace
}  // namespace sd
