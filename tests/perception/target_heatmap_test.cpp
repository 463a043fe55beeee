// RenderTargetHeatmap: the peak at the target's BEV pixel, a Gaussian falloff of the given
// sigma in metres, targets outside the plane clipped onto its border along the ray from the
// ego, and bad input leaving the plane empty.
#include "perception/target_heatmap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sd {
namespace {

struct Peak {
  int row = -1, col = -1, value = -1;
};
Peak MaxOf(const BevSpec& s, const std::vector<std::uint8_t>& p) {
  Peak best;
  for (int r = 0; r < s.height; ++r)
    for (int c = 0; c < s.width; ++c)
      if (p[r * s.width + c] > best.value) best = {r, c, p[r * s.width + c]};
  return best;
}

TEST(TargetHeatmap, PeaksAtTheTargetPixel) {
  const BevSpec s = DefaultBevSpec();
  std::vector<std::uint8_t> plane(s.plane_size(), 7);
  RenderTargetHeatmap(s, 10.0, 5.0, 2.0, plane.data());  // 10 m ahead, 5 m left
  const Peak p = MaxOf(s, plane);
  EXPECT_EQ(p.row, s.ego_row() - 50);  // 152 - 10 m * 5 px/m = row 102
  EXPECT_EQ(p.col, s.ego_col - 25);    // 96 - 5 m * 5 px/m = col 71
  EXPECT_EQ(p.value, 255);
  EXPECT_EQ(plane[0], 0) << "the plane is overwritten, far pixels are 0";
}

TEST(TargetHeatmap, FallsOffAsAGaussianOfSigmaMetresAlikeInEveryDirection) {
  const BevSpec s = DefaultBevSpec();
  std::vector<std::uint8_t> plane(s.plane_size());
  const double sigma = 2.0;  // 10 px
  RenderTargetHeatmap(s, 10.0, 5.0, sigma, plane.data());
  const int r0 = 102, c0 = 71;
  for (int d : {3, 10, 20}) {
    const int expected = static_cast<int>(std::lround(255.0 * std::exp(-(d * d) / (2.0 * 100.0))));
    EXPECT_EQ(plane[(r0 + d) * s.width + c0], expected) << d << " px behind";
    EXPECT_EQ(plane[(r0 - d) * s.width + c0], expected) << d << " px ahead";
    EXPECT_EQ(plane[r0 * s.width + c0 + d], expected) << d << " px right";
    EXPECT_EQ(plane[r0 * s.width + c0 - d], expected) << d << " px left";
  }
  EXPECT_EQ(plane[(r0 + 10) * s.width + c0], 155) << "255 exp(-1/2) one sigma away";
  // A wider sigma spreads further.
  std::vector<std::uint8_t> wide(s.plane_size());
  RenderTargetHeatmap(s, 10.0, 5.0, 4.0, wide.data());
  EXPECT_GT(wide[(r0 + 20) * s.width + c0], plane[(r0 + 20) * s.width + c0]);
  EXPECT_EQ(plane[(r0 + 40) * s.width + c0], 0) << "4 sigma away rounds to 0";
}

TEST(TargetHeatmap, ClipsATargetOutsideOntoTheBorderTowardsIt) {
  const BevSpec s = DefaultBevSpec();
  std::vector<std::uint8_t> plane(s.plane_size());
  // 100 m straight ahead: the top row, ego column.
  RenderTargetHeatmap(s, 100.0, 0.0, 2.0, plane.data());
  Peak p = MaxOf(s, plane);
  EXPECT_EQ(p.row, 0);
  EXPECT_EQ(p.col, s.ego_col);
  EXPECT_EQ(p.value, 255);
  // Behind and to the right (x -20 m, y -10 m): the ray leaves through the bottom edge (row 191,
  // 39 px below the ego) at 39 * 50/100 = 19.5 px right of the ego.
  RenderTargetHeatmap(s, -20.0, -10.0, 2.0, plane.data());
  p = MaxOf(s, plane);
  EXPECT_EQ(p.row, s.height - 1);
  EXPECT_NEAR(p.col, s.ego_col + 19.5, 0.51);
  // Far to the left, slightly ahead: the left edge, a little above the ego row.
  const cv::Point2f q = TargetHeatmapPeak(s, 10.0, 200.0);
  EXPECT_FLOAT_EQ(q.x, 0.0f);
  EXPECT_NEAR(q.y, s.ego_row() - 96.0 * 10.0 / 200.0, 1e-3);
  // Inside the plane nothing moves.
  const cv::Point2f in = TargetHeatmapPeak(s, 10.0, 5.0);
  EXPECT_FLOAT_EQ(in.x, 71.0f);
  EXPECT_FLOAT_EQ(in.y, 102.0f);
}

TEST(TargetHeatmap, ValuesStayInRangeAndBadInputLeavesItEmpty) {
  const BevSpec s = DefaultBevSpec();
  std::vector<std::uint8_t> plane(s.plane_size());
  RenderTargetHeatmap(s, 0.0, 0.0, 50.0, plane.data());  // a huge sigma covers the whole plane
  EXPECT_EQ(*std::max_element(plane.begin(), plane.end()), 255);
  EXPECT_GT(*std::min_element(plane.begin(), plane.end()), 100);
  for (double bad_sigma : {0.0, -1.0, std::nan("")}) {
    RenderTargetHeatmap(s, 10.0, 0.0, bad_sigma, plane.data());
    EXPECT_EQ(*std::max_element(plane.begin(), plane.end()), 0);
  }
  RenderTargetHeatmap(s, std::nan(""), 0.0, 2.0, plane.data());
  EXPECT_EQ(*std::max_element(plane.begin(), plane.end()), 0);
  // Another geometry (96 px at 2.5 px/m): the same metres land on its pixels.
  const BevSpec small = ScaledBevSpec(96, 2.5);
  std::vector<std::uint8_t> p96(small.plane_size());
  RenderTargetHeatmap(small, 10.0, 4.0, 2.0, p96.data());
  const Peak p = MaxOf(small, p96);
  EXPECT_EQ(p.row, small.ego_row() - 25);
  EXPECT_EQ(p.col, small.ego_col - 10);
}

}  // namespace
}  // namespace sd
