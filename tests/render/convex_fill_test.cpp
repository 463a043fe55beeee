// FillConvex and FillBand: a pixel is set exactly when its centre (integer coordinates) lies in
// the closed polygon, in either winding; the fill clips to the plane and touches nothing else;
// concave input fills each row's whole span; degenerate input sets a line or nothing.
#include "render/bev/convex_fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace sd {
namespace {

constexpr int kW = 20, kH = 16;
constexpr std::uint8_t kBackground = 7, kValue = 200;

// A kW x kH plane between guard bytes that must stay untouched.
class Plane {
 public:
  Plane() : bytes_(kGuard + kW * kH + kGuard, kBackground) {}
  std::uint8_t* data() { return bytes_.data() + kGuard; }
  std::uint8_t at(int col, int row) const { return bytes_[kGuard + row * kW + col]; }
  int Count(std::uint8_t v) const {
    return static_cast<int>(std::count(bytes_.begin() + kGuard, bytes_.end() - kGuard, v));
  }
  bool GuardsIntact() const {
    return std::all_of(bytes_.begin(), bytes_.begin() + kGuard, [](std::uint8_t b) { return b == kBackground; }) &&
           std::all_of(bytes_.end() - kGuard, bytes_.end(), [](std::uint8_t b) { return b == kBackground; });
  }
  // Every pixel holds kValue where `inside(col, row)`, else the background.
  template <typename Inside>
  void ExpectExactly(Inside inside) const {
    for (int r = 0; r < kH; ++r)
      for (int c = 0; c < kW; ++c)
        ASSERT_EQ(at(c, r), inside(c, r) ? kValue : kBackground) << "col " << c << " row " << r;
    EXPECT_TRUE(GuardsIntact());
  }

 private:
  static constexpr int kGuard = 64;
  std::vector<std::uint8_t> bytes_;
};

void Fill(Plane& p, const std::vector<cv::Point2f>& pts) {
  FillConvex(p.data(), kW, kH, pts.data(), static_cast<int>(pts.size()), kValue);
}

TEST(FillConvex, RectangleSetsThePixelsWhoseCentresItHolds) {
  Plane p;
  Fill(p, {{2.5f, 3.5f}, {6.5f, 3.5f}, {6.5f, 5.5f}, {2.5f, 5.5f}});
  EXPECT_EQ(p.Count(kValue), 4 * 2);  // cols 3..6, rows 4..5
  p.ExpectExactly([](int c, int r) { return c >= 3 && c <= 6 && r >= 4 && r <= 5; });
}

TEST(FillConvex, CentresOnTheEdgesAreInside) {
  Plane p;
  Fill(p, {{1, 1}, {4, 1}, {4, 4}, {1, 4}});
  EXPECT_EQ(p.Count(kValue), 16);
  p.ExpectExactly([](int c, int r) { return c >= 1 && c <= 4 && r >= 1 && r <= 4; });
}

TEST(FillConvex, WindingDoesNotMatter) {
  const std::vector<cv::Point2f> ccw = {{3.2f, 1.1f}, {12.7f, 4.3f}, {9.4f, 13.8f}, {1.6f, 9.9f}};
  std::vector<cv::Point2f> cw(ccw.rbegin(), ccw.rend());
  Plane a, b;
  Fill(a, ccw);
  Fill(b, cw);
  EXPECT_GT(a.Count(kValue), 50);
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c) ASSERT_EQ(a.at(c, r), b.at(c, r)) << c << "," << r;
}

TEST(FillConvex, TriangleAndDiamondHaveTheirLatticeCounts) {
  Plane t;
  Fill(t, {{0, 0}, {8, 0}, {0, 8}});
  EXPECT_EQ(t.Count(kValue), 45);  // x + y <= 8: 9 + 8 + ... + 1
  t.ExpectExactly([](int c, int r) { return c + r <= 8; });
  Plane d;
  Fill(d, {{10, 3}, {15, 8}, {10, 13}, {5, 8}});
  EXPECT_EQ(d.Count(kValue), 2 * 5 * 5 + 2 * 5 + 1);  // |x - 10| + |y - 8| <= 5
  d.ExpectExactly([](int c, int r) { return std::abs(c - 10) + std::abs(r - 8) <= 5; });
}

TEST(FillConvex, ClipsToThePlane) {
  Plane p;
  Fill(p, {{-5, -5}, {3, -5}, {3, 3}, {-5, 3}});
  p.ExpectExactly([](int c, int r) { return c <= 3 && r <= 3; });
  Plane q;
  Fill(q, {{15, 10}, {40, 10}, {40, 40}, {15, 40}});
  q.ExpectExactly([](int c, int r) { return c >= 15 && r >= 10; });
}

TEST(FillConvex, PolygonsOffThePlaneSetNothing) {
  Plane p;
  Fill(p, {{-9, 2}, {-1, 2}, {-1, 9}, {-9, 9}});                      // left
  Fill(p, {{kW + 1.f, 2}, {kW + 9.f, 2}, {kW + 9.f, 9}});             // right
  Fill(p, {{2, -9}, {9, -9}, {9, -1}});                               // above
  Fill(p, {{2, kH + 1.f}, {9, kH + 1.f}, {9, kH + 9.f}});             // below
  Fill(p, {{4.2f, 4.2f}, {4.8f, 4.2f}, {4.8f, 4.8f}, {4.2f, 4.8f}});  // between pixel centres
  EXPECT_EQ(p.Count(kBackground), kW * kH);
  EXPECT_TRUE(p.GuardsIntact());
}

TEST(FillConvex, ConcaveInputFillsEachRowsWholeSpan) {
  // A square with a V notch cut into its bottom edge (row 8) up to (4, 4): the scanline fill
  // spans each row from its leftmost to its rightmost edge, so the notch is filled too.
  Plane p;
  Fill(p, {{0, 0}, {8, 0}, {8, 8}, {4, 4}, {0, 8}});
  EXPECT_EQ(p.at(4, 7), kValue) << "inside the notch";
  p.ExpectExactly([](int c, int r) { return c <= 8 && r <= 8; });
}

TEST(FillConvex, DegenerateInput) {
  Plane p;
  Fill(p, {{1, 1}, {9, 9}});  // fewer than three points
  std::vector<cv::Point2f> many;
  for (int k = 0; k < 17; ++k) many.push_back({10 + 5 * std::cos(k * 0.37f), 8 + 5 * std::sin(k * 0.37f)});
  Fill(p, many);                               // more than sixteen
  Fill(p, {{2, 2.5f}, {6, 2.5f}, {9, 2.5f}});  // a horizontal line between pixel rows
  EXPECT_EQ(p.Count(kBackground), kW * kH);
  // Collinear points along a pixel column: zero area, but the centres on it are in the
  // closed polygon.
  Fill(p, {{3, 1}, {3, 3}, {3, 5}});
  p.ExpectExactly([](int c, int r) { return c == 3 && r >= 1 && r <= 5; });
}

TEST(FillBand, IsAQuadOfTheThicknessWithFlatEnds) {
  Plane p;
  FillBand(p.data(), kW, kH, {2, 5}, {8, 5}, 2.f, kValue);
  EXPECT_EQ(p.Count(kValue), 3 * 7);  // rows 4..6, cols 2..8: no cap past either end
  p.ExpectExactly([](int c, int r) { return c >= 2 && c <= 8 && r >= 4 && r <= 6; });
  Plane v;
  FillBand(v.data(), kW, kH, {5, 12}, {5, 3}, 4.f, kValue);
  v.ExpectExactly([](int c, int r) { return c >= 3 && c <= 7 && r >= 3 && r <= 12; });
}

TEST(FillBand, AZeroLengthBandSetsNothing) {
  Plane p;
  FillBand(p.data(), kW, kH, {5, 5}, {5, 5}, 3.f, kValue);
  EXPECT_EQ(p.Count(kBackground), kW * kH);
}

}  // namespace
}  // namespace sd
