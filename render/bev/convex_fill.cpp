#include "render/bev/convex_fill.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sd {

void FillConvex(std::uint8_t* plane, int width, int height, const cv::Point2f* pts, int n, std::uint8_t value) {
  if (n < 3 || n > 16) return;
  struct Edge {
    float y0, y1, x0, dxdy;  // y0 <= y1
  };
  Edge edges[16];
  int ne = 0;
  float ymin = pts[0].y, ymax = pts[0].y, xmin_all = pts[0].x, xmax_all = pts[0].x;
  for (int k = 0; k < n; ++k) {
    const cv::Point2f& a = pts[k];
    const cv::Point2f& b = pts[k + 1 == n ? 0 : k + 1];
    ymin = std::min(ymin, a.y);
    ymax = std::max(ymax, a.y);
    xmin_all = std::min(xmin_all, a.x);
    xmax_all = std::max(xmax_all, a.x);
    if (a.y == b.y) continue;  // horizontal edges add nothing the others do not
    const bool up = a.y < b.y;
    const cv::Point2f& lo = up ? a : b;
    const cv::Point2f& hi = up ? b : a;
    edges[ne++] = {lo.y, hi.y, lo.x, (hi.x - lo.x) / (hi.y - lo.y)};
  }
  if (xmax_all < 0 || xmin_all > width - 1) return;
  const int r0 = std::max(0, static_cast<int>(std::ceil(ymin)));
  const int r1 = std::min(height - 1, static_cast<int>(std::floor(ymax)));
  for (int r = r0; r <= r1; ++r) {
    const float y = static_cast<float>(r);
    float xmin = 1e30f, xmax = -1e30f;
    for (int k = 0; k < ne; ++k) {
      const Edge& e = edges[k];
      if (y < e.y0 || y > e.y1) continue;
      const float x = e.x0 + (y - e.y0) * e.dxdy;
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
    }
    const int c0 = std::max(0, static_cast<int>(std::ceil(xmin)));
    const int c1 = std::min(width - 1, static_cast<int>(std::floor(xmax)));
    if (c1 >= c0) std::memset(plane + static_cast<std::size_t>(r) * width + c0, value, c1 - c0 + 1);
  }
}

void FillBand(std::uint8_t* plane, int width, int height, cv::Point2f a, cv::Point2f b, float thickness,
              std::uint8_t value) {
  const cv::Point2f d = b - a;
  const float len = std::hypot(d.x, d.y);
  if (len < 1e-6f) return;
  const cv::Point2f nrm(-d.y / len * 0.5f * thickness, d.x / len * 0.5f * thickness);
  const cv::Point2f q[4] = {a + nrm, b + nrm, b - nrm, a - nrm};
  FillConvex(plane, width, height, q, 4, value);
}

}  // namespace sd
