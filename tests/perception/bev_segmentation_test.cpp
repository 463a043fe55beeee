// BEV segmentation: the lifting geometry on a synthetic scene, the model fitting a few frames,
// checkpoints (round trip, float16, refusals), and the trainer's bit-exact resume.
#include "perception/bev_segmentation.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/config_error.hpp"
#include "perception/bev_lifting.hpp"
#include "perception/bev_resample.hpp"
#include "perception/perception_checkpoint.hpp"
#include "perception/perception_task_factory.hpp"
#include "perception/perception_trainer.hpp"
#include "perception_test_data.hpp"

namespace {

namespace fs = std::filesystem;
using sd::BevSpec;
using sd::VoxelGrid;

// The BEV cell of a ground point given in the ego frame (x forward, y left).
std::pair<int, int> CellOf(const BevSpec& bev, const VoxelGrid& g, double x, double y) {
  const double row = (bev.height - bev.ego_from_bottom) - x * bev.pixels_per_meter;
  const double col = bev.ego_col - y * bev.pixels_per_meter;
  return {static_cast<int>(std::floor((row + 0.5) * g.rows / bev.height)),
          static_cast<int>(std::floor((col + 0.5) * g.cols / bev.width))};
}

// A one-hot feature at the projection of `p_ego` in camera `cam` lands at p's BEV cell.
void ExpectLiftedAt(int cam, const Eigen::Vector3d& p_ego) {
  const sd::CameraRig rig = sd::DefaultCameraRig();
  const BevSpec bev = sd::DefaultBevSpec();
  const VoxelGrid grid{48, 48, {0.0}};
  const int fw = 160, fh = 80;  // a stride-2 map of 320 x 160 images (fine enough to check the geometry)
  const sd::LiftingMatrix lift = sd::MakeLiftingMatrix(rig, bev, grid, fw, fh);
  const auto uv = sd::ProjectEgoPoint(rig.cameras[cam], p_ego);
  ASSERT_TRUE(uv.has_value());
  torch::Tensor f = torch::zeros({3, 1, fh, fw});
  f[cam][0][static_cast<int64_t>(uv->y() * fh / 160.0)][static_cast<int64_t>(uv->x() * fw / 320.0)] = 1.0;
  const torch::Tensor out = sd::LiftToBev(f, lift)[0][0];  // (rows, cols)
  const int64_t arg = out.argmax().item<int64_t>();
  const auto [row, col] = CellOf(bev, grid, p_ego.x(), p_ego.y());
  EXPECT_NEAR(static_cast<double>(arg / grid.cols), row, 1.0) << "camera " << cam;
  EXPECT_NEAR(static_cast<double>(arg % grid.cols), col, 1.0) << "camera " << cam;
  EXPECT_GT(out.max().item<float>(), 0.1f);
}

TEST(BevLifting, FrontCameraFeatureLandsAtItsGroundCell) { ExpectLiftedAt(0, {12.0, 3.0, 0.0}); }
TEST(BevLifting, SideCamerasMapToTheirSides) {
  ExpectLiftedAt(1, {6.0, 9.0, 0.0});   // left camera (yaw +60 deg)
  ExpectLiftedAt(2, {6.0, -9.0, 0.0});  // right camera
}

TEST(BevLifting, CellsBehindTheEgoAreUnseenAndOverlapsAverage) {
  const sd::CameraRig rig = sd::DefaultCameraRig();
  const BevSpec bev = sd::DefaultBevSpec();
  const VoxelGrid grid{48, 48, {0.0}};
  const sd::LiftingMatrix lift = sd::MakeLiftingMatrix(rig, bev, grid, 40, 20);
  const torch::Tensor ones = sd::LiftToBev(torch::ones({3, 1, 20, 40}), lift)[0][0];
  const auto [r_back, c_back] = CellOf(bev, grid, -6.0, 0.0);
  EXPECT_EQ(ones[r_back][c_back].item<float>(), 0.f);  // no camera looks back
  // Where cameras see a cell, the masked mean of all-ones features is one (interior cells).
  const auto [r, c] = CellOf(bev, grid, 15.0, 0.0);
  EXPECT_NEAR(ones[r][c].item<float>(), 1.0, 1e-4);
  EXPECT_LE(ones.max().item<float>(), 1.0 + 1e-4);
}

TEST(BevSegmentation, ConfigRefusesUnknownKeysAndClasses) {
  nlohmann::json c = sd_test::SmallBevConfig();
  c["colour"] = 1;
  EXPECT_THROW(sd::MakeBevTask(c, "cfg.yaml"), sd::ConfigError);
  c = sd_test::SmallBevConfig();
  c["classes"] = {"road", "sky"};
  try {
    sd::MakeBevTask(c, "cfg.yaml");
    FAIL();
  } catch (const sd::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sky"), std::string::npos);
  }
}

TEST(BevSegmentation, RefusesAnotherCameraRig) {
  auto task = sd::MakeBevTask(sd_test::SmallBevConfig(), "cfg");
  auto& bev = dynamic_cast<sd::BevSegmentationTask&>(*task);
  sd::CameraRig rig = sd_test::SmallRig();
  EXPECT_NO_THROW(bev.CheckRig(rig, "env"));
  rig.cameras[1].yaw = 0.7;
  try {
    bev.CheckRig(rig, "env");
    FAIL();
  } catch (const sd::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("yaw_deg"), std::string::npos) << e.what();
  }
}

// The policy's geometry: 96 px at 2.5 px/m (the same 38.4 m), its voxel grid a quarter of it.
nlohmann::json CoarseBevConfig() {
  nlohmann::json c = sd_test::SmallBevConfig();
  c["bev_size"] = 96;
  c["bev_pixels_per_meter"] = 2.5;
  c["grid_rows"] = 24;
  c["grid_cols"] = 24;
  return c;
}

std::string ConfigErrorOf(const nlohmann::json& c) {
  try {
    sd::MakeBevTask(c, "cfg.yaml");
  } catch (const sd::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(BevSegmentation, OutputGeometryIsPartOfTheConfig) {
  auto task = sd::MakeBevTask(CoarseBevConfig(), "cfg");
  auto& bev = dynamic_cast<sd::BevSegmentationTask&>(*task);
  EXPECT_EQ(bev.config().bev.width, 96);
  EXPECT_EQ(bev.config().bev.pixels_per_meter, 2.5);
  EXPECT_EQ(bev.config().bev.ego_row(), 76);  // 8 m above the bottom, as at 192 px
  const nlohmann::json meta = task->ModelMeta();
  EXPECT_EQ(meta["config"]["bev_size"], 96);
  EXPECT_EQ(meta["bev"]["height"], 96);
  nlohmann::json c = CoarseBevConfig();
  c["grid_rows"] = 48;  // the 192 px model's grid
  EXPECT_NE(ConfigErrorOf(c).find("model.grid_rows"), std::string::npos);
  c = CoarseBevConfig();
  c["bev_pixels_per_meter"] = -2.5;
  EXPECT_NE(ConfigErrorOf(c).find("model.bev_pixels_per_meter"), std::string::npos);
  c["bev_pixels_per_meter"] = 2.5;
  c["bev_size"] = 4;
  EXPECT_NE(ConfigErrorOf(c).find("model.bev_size"), std::string::npos);
}

class BevDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(sd_test::FreshDir("bev_camera"));
    sd_test::WriteCameraDataset(*dir_, 3, 8);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* BevDataset::dir_ = nullptr;

// The dataset's first eight training frames, in order, as one batch.
sd::Batch FirstEightFrames(const sd::DatasetReader& reader) {
  sd::BatchLoaderOptions lo;
  lo.batch_size = 8;
  lo.shuffle = false;
  lo.subset = {0, 1, 2, 3, 4, 5, 6, 7};
  sd::BatchLoader loader(reader, lo);
  loader.StartEpoch(0);
  sd::Batch batch;
  loader.Next(batch);
  return batch;
}

TEST_F(BevDataset, ModelFitsAHandfulOfFrames) {
  at::set_num_threads(2);
  torch::manual_seed(0);
  auto task = sd::MakeBevTask(sd_test::SmallBevConfig(), "cfg");
  const sd::DatasetReader reader(dir_->string(), "train", true);
  task->CheckDataset(reader);
  sd::Batch batch = FirstEightFrames(reader);
  ASSERT_EQ(batch.size, 8);
  torch::optim::Adam opt(task->module()->parameters(), torch::optim::AdamOptions(1e-2));
  std::mt19937_64 rng(1);
  double first = 0, last = 0;
  for (int i = 0; i < 60; ++i) {
    sd::TaskStats stats;
    opt.zero_grad();
    torch::Tensor loss = task->Loss(batch, torch::kCPU, rng, stats);
    if (i == 0) first = loss.item<double>();
    last = loss.item<double>();
    loss.backward();
    opt.step();
  }
  EXPECT_LT(last, 0.5 * first);
  task->ResetMetrics();
  task->module()->eval();
  task->AccumulateMetrics(batch, torch::kCPU);
  EXPECT_GT(task->Metrics()["iou"]["road"].get<double>(), 0.8);
}

TEST_F(BevDataset, CheckpointRoundTripsAndRefusesMismatches) {
  torch::manual_seed(3);
  auto task = sd::MakeBevTask(sd_test::SmallBevConfig(), "cfg");
  task->module()->eval();
  const sd::DatasetReader reader(dir_->string(), "all", true);
  sd::BatchLoaderOptions lo;
  lo.batch_size = 2;
  lo.shuffle = false;
  sd::BatchLoader loader(reader, lo);
  loader.StartEpoch(0);
  sd::Batch batch;
  ASSERT_TRUE(loader.Next(batch));
  auto& bev = dynamic_cast<sd::BevSegmentationTask&>(*task);
  const torch::Tensor want = bev.Logits(batch, torch::kCPU).detach();
  const fs::path ck = *dir_ / "bev.pt", half = *dir_ / "bev_half.pt";
  sd::SavePerceptionCheckpoint(ck.string(), *task, nullptr, {{"step", 1}});
  sd::ExportPerceptionModel(ck.string(), half.string(), true);
  EXPECT_LT(fs::file_size(half), fs::file_size(ck));

  auto loaded = sd::LoadPerceptionModel(ck.string(), "bev");
  const torch::Tensor got = dynamic_cast<sd::BevSegmentationTask&>(*loaded).Logits(batch, torch::kCPU);
  EXPECT_TRUE(torch::equal(want, got));
  auto loaded_half = sd::LoadPerceptionModel(half.string(), "bev");
  const torch::Tensor got_half = dynamic_cast<sd::BevSegmentationTask&>(*loaded_half).Logits(batch, torch::kCPU);
  EXPECT_LT((want - got_half).abs().max().item<float>(), 0.05f);

  // Another model type, another shape, a damaged file.
  EXPECT_THROW(sd::LoadPerceptionModel(ck.string(), "stop"), sd::ConfigError);
  nlohmann::json four = sd_test::SmallBevConfig();
  four["classes"] = {"road", "lane", "vehicle", "pedestrian"};
  auto other = sd::MakeBevTask(four, "cfg");
  try {
    sd::LoadPerceptionCheckpoint(ck.string(), *other);
    FAIL();
  } catch (const sd::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("model.classes"), std::string::npos) << e.what();
  }
  const fs::path bad = *dir_ / "bad.pt";
  {
    std::ifstream in(ck, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(bad, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_THROW(sd::LoadPerceptionModel(bad.string(), "bev"), sd::ConfigError);
}

// A 96 px model trains on the dataset's 192 px labels (downsampled 2 x 2 -> 1) and its planes
// are resampled to a 192 px env; a geometry over other metres is refused.
TEST_F(BevDataset, CoarseModelTrainsOnFineLabelsAndResamples) {
  at::set_num_threads(2);
  torch::manual_seed(0);
  auto task = sd::MakeBevTask(CoarseBevConfig(), "cfg");
  auto& bev = dynamic_cast<sd::BevSegmentationTask&>(*task);
  const sd::DatasetReader reader(dir_->string(), "train", true);
  task->CheckDataset(reader);
  sd::Batch batch = FirstEightFrames(reader);
  ASSERT_EQ(batch.size, 8);
  EXPECT_EQ(bev.Logits(batch, torch::kCPU).sizes(), (std::vector<int64_t>{8, 2, 96, 96}));
  torch::optim::Adam opt(task->module()->parameters(), torch::optim::AdamOptions(1e-2));
  std::mt19937_64 rng(1);
  for (int i = 0; i < 60; ++i) {
    sd::TaskStats stats;
    opt.zero_grad();
    task->Loss(batch, torch::kCPU, rng, stats).backward();
    opt.step();
  }
  task->module()->eval();
  task->ResetMetrics();
  task->AccumulateMetrics(batch, torch::kCPU);
  EXPECT_GT(task->Metrics()["iou"]["road"].get<double>(), 0.8);  // labels at 96 px, the road's half
  const torch::Tensor rgb = torch::from_blob(batch.rgb.data(), {24, sd_test::kCamH, sd_test::kCamW, 3}, torch::kUInt8);
  const torch::Tensor own = bev.Masks(rgb, torch::kCPU);
  ASSERT_EQ(own.sizes(), (std::vector<int64_t>{8, 2, 96, 96}));
  bev.SetOutputGeometry(sd::DefaultBevSpec());
  const torch::Tensor env = bev.Masks(rgb, torch::kCPU);
  ASSERT_EQ(env.sizes(), (std::vector<int64_t>{8, 2, 192, 192}));
  EXPECT_TRUE(torch::equal(env, sd::ResampleBevPlanes(own, bev.config().bev, sd::DefaultBevSpec())));
  EXPECT_THROW(bev.SetOutputGeometry(sd::ScaledBevSpec(96, 5.0)), std::invalid_argument);
  // A model over 19.2 m cannot learn from the dataset's 38.4 m.
  nlohmann::json c = CoarseBevConfig();
  c["bev_pixels_per_meter"] = 5.0;
  try {
    sd::MakeBevTask(c, "cfg")->CheckDataset(reader);
    FAIL();
  } catch (const sd::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bev_pixels_per_meter"), std::string::npos) << e.what();
  }
}

TEST_F(BevDataset, DatasetFromAnotherRigIsRefused) {
  nlohmann::json c = sd_test::SmallBevConfig();
  sd::CameraRig rig = sd_test::SmallRig();
  rig.cameras[0].z = 2.5;
  c["cameras"] = sd::CameraRigToJson(rig);
  auto task = sd::MakeBevTask(c, "cfg");
  const sd::DatasetReader reader(dir_->string(), "train", true);
  EXPECT_THROW(task->CheckDataset(reader), sd::ConfigError);
}

// Training 6 steps in one go and 3 + resume 3 give the same parameters, bit for bit.
TEST_F(BevDataset, TrainerResumesBitExactly) {
  sd::PerceptionTrainConfig tc;
  tc.batch_size = 4;
  tc.max_steps = 6;
  tc.eval_every_steps = 0;
  tc.eval_frames = 4;
  tc.threads = 1;
  auto run = [&](const fs::path& out) {
    sd::PerceptionTrainOptions o;
    o.data_dir = dir_->string();
    o.out_dir = out.string();
    o.quiet = true;
    torch::manual_seed(11);  // the same initial weights in both runs
    auto task = sd::MakeBevTask(sd_test::SmallBevConfig(), "cfg");
    return std::make_pair(sd::TrainPerception(*task, tc, o), std::move(task));
  };
  tc.schedule = "constant";
  const fs::path a = *dir_ / "run_a", b = *dir_ / "run_b";
  fs::remove_all(a);
  fs::remove_all(b);
  auto [ra, ta] = run(a);
  EXPECT_TRUE(ra.finished);
  EXPECT_EQ(ra.steps, 6);
  // ... interrupted by the time budget after its first steps, then resumed.
  {
    sd::PerceptionTrainOptions o;
    o.data_dir = dir_->string();
    o.out_dir = b.string();
    o.quiet = true;
    sd::PerceptionTrainConfig c = tc;
    c.time_budget_s = 1e-9;  // stops after one step
    torch::manual_seed(11);
    auto task = sd::MakeBevTask(sd_test::SmallBevConfig(), "cfg");
    const auto r = sd::TrainPerception(*task, c, o);
    EXPECT_FALSE(r.finished);
    EXPECT_EQ(r.steps, 1);
    EXPECT_THROW(sd::TrainPerception(*task, c, o), sd::ConfigError);  // exists, no --resume
  }
  sd::PerceptionTrainOptions o;
  o.data_dir = dir_->string();
  o.out_dir = b.string();
  o.quiet = true;
  o.resume = true;
  auto tb = sd::MakeBevTask(sd_test::SmallBevConfig(), "cfg");
  const auto rb = sd::TrainPerception(*tb, tc, o);
  EXPECT_TRUE(rb.finished);
  EXPECT_EQ(rb.steps, 6);
  auto pa = ta->module()->parameters(), pb = tb->module()->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i])) << "parameter " << i;
  EXPECT_TRUE(fs::exists(b / "train_log.csv"));
  EXPECT_TRUE(fs::exists(b / "best.pt"));
}

TEST(PerceptionTrainer, OneCycleWarmsUpThenAnneals) {
  sd::PerceptionTrainConfig c;
  c.lr = 1e-3;
  const double start = sd::ScheduledLearningRate(c, 0, 100), peak = sd::ScheduledLearningRate(c, 30, 100),
               end = sd::ScheduledLearningRate(c, 100, 100);
  EXPECT_NEAR(start, 1e-3 / 25, 1e-9);
  EXPECT_NEAR(peak, 1e-3, 1e-9);
  EXPECT_LT(end, start);
  EXPECT_LT(sd::ScheduledLearningRate(c, 60, 100), peak);
  c.schedule = "constant";
  EXPECT_EQ(sd::ScheduledLearningRate(c, 60, 100), 1e-3);
}

}  // namespace
