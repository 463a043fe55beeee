// BEV geometry changes: the same-area check, the exact label downsampling rule and the
// nearest-neighbour resampling of predicted planes to an env's geometry.
#include "perception/bev_resample.hpp"

#include <gtest/gtest.h>

namespace {

using sd::BevSpec;

TEST(BevResample, CoverageComparesMetresNotPixels) {
  const BevSpec fine = sd::DefaultBevSpec(), coarse = sd::ScaledBevSpec(96, 2.5);
  EXPECT_TRUE(sd::SameBevCoverage(fine, coarse));
  EXPECT_TRUE(sd::SameBevCoverage(fine, fine));
  EXPECT_FALSE(sd::SameBevCoverage(fine, sd::ScaledBevSpec(96, 5.0)));  // 19.2 m, not 38.4 m
  BevSpec shifted = fine;
  shifted.ego_from_bottom = 80;  // the ego 8 m further up
  EXPECT_FALSE(sd::SameBevCoverage(fine, shifted));
  EXPECT_NE(sd::DescribeBevGeometry(coarse).find("96x96 px at 2.5 px/m"), std::string::npos);
}

TEST(BevResample, LaneCellsNeedOnePixelAreaCellsHalf) {
  torch::Tensor l = torch::zeros({1, 2, 4, 4});
  l[0][0][0][0] = 1;  // area class: 1 of 4 px -> absent
  l[0][0][0][2] = 1;  // 2 of 4 px -> present
  l[0][0][1][2] = 1;
  l[0][1][3][3] = 1;  // line class: 1 of 4 px -> present
  const torch::Tensor d = sd::DownsampleBevLabels(l, 2, {false, true});
  ASSERT_EQ(d.sizes(), (std::vector<int64_t>{1, 2, 2, 2}));
  EXPECT_EQ(d[0][0][0][0].item<float>(), 0.f);
  EXPECT_EQ(d[0][0][0][1].item<float>(), 1.f);
  EXPECT_EQ(d[0][0][1][1].item<float>(), 0.f);
  EXPECT_EQ(d[0][1][1][1].item<float>(), 1.f);
  EXPECT_EQ(d.sum().item<float>(), 2.f);
  EXPECT_TRUE(torch::equal(sd::DownsampleBevLabels(l, 1, {false, true}), l));
  EXPECT_THROW(sd::DownsampleBevLabels(l, 2, {false}), std::invalid_argument);
}

TEST(BevResample, UpsampledPixelsKeepTheirMetricPlace) {
  const BevSpec coarse = sd::ScaledBevSpec(96, 2.5), fine = sd::DefaultBevSpec();
  // A distinct value per coarse pixel: value = row * 96 + col.
  const torch::Tensor in = torch::arange(96 * 96, torch::kInt).view({1, 1, 96, 96});
  const torch::Tensor out = sd::ResampleBevPlanes(in, coarse, fine);
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{1, 1, 192, 192}));
  auto metres = [](const BevSpec& s, int row, int col) {
    return std::make_pair((s.ego_row() - row) / s.pixels_per_meter, (s.ego_col - col) / s.pixels_per_meter);
  };
  for (int r = 0; r < 192; r += 7)
    for (int c = 0; c < 192; c += 5) {
      const int v = out[0][0][r][c].item<int>(), rc = v / 96, cc = v % 96;
      const auto [xf, yf] = metres(fine, r, c);
      const auto [xc, yc] = metres(coarse, rc, cc);
      // Within half a coarse pixel (0.2 m), unless clamped at the edge.
      if (rc > 0 && rc < 95) {
        EXPECT_LE(std::abs(xf - xc), 0.2 + 1e-9) << r << "," << c;
      }
      if (cc > 0 && cc < 95) {
        EXPECT_LE(std::abs(yf - yc), 0.2 + 1e-9) << r << "," << c;
      }
    }
  // The ego pixel maps to the ego pixel; down again gives the input back.
  EXPECT_EQ(out[0][0][fine.ego_row()][fine.ego_col].item<int>(), coarse.ego_row() * 96 + coarse.ego_col);
  EXPECT_TRUE(torch::equal(sd::ResampleBevPlanes(out, fine, coarse), in));
  EXPECT_TRUE(torch::equal(sd::ResampleBevPlanes(in, coarse, coarse), in));
  EXPECT_THROW(sd::ResampleBevPlanes(in, coarse, sd::ScaledBevSpec(96, 5.0)), std::invalid_argument);
  EXPECT_THROW(sd::ResampleBevPlanes(in, fine, coarse), std::invalid_argument);  // planes are not `from`'s
}

}  // namespace
