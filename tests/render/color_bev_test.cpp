#include "render/viz/color_bev.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>

#include "render/bev/bev_rasterizer.hpp"
#include "render/viz/video_writer.hpp"
#include "tests/render/bev_test_scenes.hpp"

namespace sd {
namespace {

std::vector<std::uint8_t> SceneBev(int tick_offset = 0) {
  static const RoadMap map = test::StraightRoad();
  BevRasterizer r(map);
  WorldState w;
  w.tick = 0;
  w.ego.pose.x = tick_offset;
  w.actors = {test::MakeActor(1, ActorKind::Vehicle, {10.0 + tick_offset, -5}, 0, 4.5, 1.8),
              test::MakeActor(2, ActorKind::Pedestrian, {8.0 + tick_offset, 5}, 0, 0.5, 0.5)};
  const Route route = test::StraightRoute({0, -1.6}, 0, 200);
  TickContext c;
  c.map = &map;
  c.world = &w;
  c.route = &route;
  c.route_index = tick_offset;
  r.Observe(c);
  std::vector<std::uint8_t> planes(bev::kNumPlanes * 192 * 192);
  r.Render(c, planes.data());
  return planes;
}

TEST(ColorBev, ProducesAColouredImage) {
  const auto planes = SceneBev();
  const cv::Mat img = ColorBev(planes.data(), BevSpec{}, 2);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.rows, 384);
  EXPECT_EQ(img.cols, 384);
  cv::Mat grey;
  cv::extractChannel(img, grey, 0);
  EXPECT_GT(cv::countNonZero(grey), 1000);
  // The ego is a white box at its pixel.
  EXPECT_EQ(img.at<cv::Vec3b>(152 * 2, 96 * 2), cv::Vec3b(255, 255, 255));
}

TEST(VideoWriter, WritesPngsAndAVideo) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sd_video_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    VideoWriter v(dir.string());
    for (int t = 0; t < 5; ++t) v.Write(ColorBev(SceneBev(t).data(), BevSpec{}, 2));
    v.Close();
    EXPECT_EQ(v.frames(), 5);
    ASSERT_FALSE(v.video_path().empty());
    EXPECT_TRUE(std::filesystem::exists(v.video_path()));
    EXPECT_GT(std::filesystem::file_size(v.video_path()), 1000u);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_00000.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_00004.png"));
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".part"), std::string::npos) << e.path();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sd
