#include "render/bev/static_tile_cache.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "tests/render/bev_test_scenes.hpp"

namespace sd {
namespace {

constexpr int kW = 192, kH = 192, kP = kW * kH;

// Reference: the road plane rasterised directly in the ego frame (no tiles).
cv::Mat DirectRoad(const RoadMap& map, const BevSpec& spec, const Pose2& ego) {
  cv::Mat m(kH, kW, CV_8UC1, cv::Scalar(0));
  const BevFrame f(spec, ego);
  for (const Lane& ln : map.lanes) {
    if (!ln.drivable) continue;
    std::vector<cv::Point> pts;
    for (const Vec2& p : StripPolygon(ln.shape, ln.width)) pts.push_back(f.ToFixed(p, 3));
    const cv::Point* d = pts.data();
    const int n = static_cast<int>(pts.size());
    cv::fillPoly(m, &d, &n, 1, cv::Scalar(255), cv::LINE_8, 3);
  }
  return m;
}

TEST(StaticTileCache, CachedAndFreshTilesGiveTheSameView) {
  const RoadMap map = test::GridNetwork(600, 400, 100);
  const BevSpec spec;
  StaticTileCache cache(map, spec);
  std::vector<std::uint8_t> a(2 * kP), b(2 * kP);
  for (const Pose2& ego : {Pose2{100, 100, 0.3}, Pose2{205, 98, -2.0}, Pose2{130, 300, 1.57}}) {
    cache.Render(ego, a.data(), a.data() + kP);
    cache.Render(ego, a.data(), a.data() + kP);  // from the cache
    cache.Clear();
    cache.Render(ego, b.data(), b.data() + kP);  // freshly rasterised
    EXPECT_EQ(a, b);
    EXPECT_GT(cv::countNonZero(cv::Mat(kH, kW, CV_8UC1, a.data())), 1000);
    EXPECT_GT(cv::countNonZero(cv::Mat(kH, kW, CV_8UC1, a.data() + kP)), 50);
  }
}

TEST(StaticTileCache, TiledViewMatchesDirectRasterisation) {
  const RoadMap map = test::GridNetwork(600, 400, 100);
  const BevSpec spec;
  StaticTileCache cache(map, spec);
  std::vector<std::uint8_t> a(kP);
  // Poses straddling tile seams (tiles are 64 m, world-aligned) at several yaws.
  for (const Pose2& ego :
       {Pose2{128, 100, 0.0}, Pose2{192.2, 200, 0.77}, Pose2{256, 300, 3.0}, Pose2{300, 128, -1.2}}) {
    cache.Render(ego, a.data(), nullptr);
    const cv::Mat tiled(kH, kW, CV_8UC1, a.data());
    cv::Mat diff;
    cv::absdiff(tiled, DirectRoad(map, spec, ego), diff);
    // Only isolated edge pixels may differ (nearest-neighbour resampling of rotated tiles).
    EXPECT_LT(cv::countNonZero(diff), 0.02 * kP) << ego.x << "," << ego.y;
    cv::Mat eroded;
    cv::erode(diff, eroded, cv::Mat::ones(2, 2, CV_8U));
    EXPECT_LT(cv::countNonZero(eroded), 20);
  }
}

TEST(StaticTileCache, EgoAtOriginFacingEastSeesTheRoadBand) {
  const RoadMap map = test::StraightRoad();
  StaticTileCache cache(map, BevSpec{});
  std::vector<std::uint8_t> a(2 * kP);
  cache.Render(Pose2{0, 0, 0}, a.data(), a.data() + kP);
  // Road: y in [-3.2, 3.2] -> cols 80..112 over the full height.
  EXPECT_EQ(a[100 * kW + 96], 255);
  EXPECT_EQ(a[100 * kW + 81], 255);
  EXPECT_EQ(a[100 * kW + 111], 255);
  EXPECT_EQ(a[100 * kW + 76], 0);
  EXPECT_EQ(a[100 * kW + 116], 0);
  EXPECT_EQ(a[kP + 100 * kW + 96], 255);   // solid marking at y = 0
  EXPECT_EQ(a[kP + 100 * kW + 112], 120);  // broken at y = -3.2
}

TEST(StaticTileCache, CityScaleNetworkStaysBounded) {
  const auto t0 = std::chrono::steady_clock::now();
  const RoadMap map = test::GridNetwork(15000, 11000, 250);  // 15 km x 11 km
  const BevSpec spec;
  StaticTileCache cache(map, spec);
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_LT(cache.lane_grid().memory_bytes(), 8u << 20);
  std::vector<std::uint8_t> a(2 * kP);
  // Drive along y = 0 eastwards at 15 m per tick, then up x = 2000 north.
  long long nonzero = 0;
  for (int t = 0; t < 300; ++t) {
    const Pose2 ego = t < 150 ? Pose2{t * 15.0, -1.6, 0} : Pose2{2001.6, (t - 150) * 15.0, kPi / 2};
    cache.Render(ego, a.data(), a.data() + kP);
    EXPECT_LE(cache.num_cached(), cache.capacity());
    nonzero += a[152 * kW + 96] > 0;
  }
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_GT(cache.tiles_rasterised(), 50);  // it moved over many tiles
  EXPECT_LE(cache.capacity(), 16);
  EXPECT_GT(nonzero, 280);  // the ego sits on the road nearly always
  const double build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double drive_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  RecordProperty("build_ms", std::to_string(build_ms));
  RecordProperty("drive_ms", std::to_string(drive_ms));
  EXPECT_LT(build_ms, 5000);
  EXPECT_LT(drive_ms, 5000);
}

}  // namespace
}  // namespace sd
