// BevSpec: the geometry and value conventions of the privileged bird's-eye view (ROACH, see
// SPEC.md "Privileged BEV"), plus BevFrame, the one place that maps map-frame points to BEV
// pixels. Pixel coordinates are float (col, row) with pixel centres at integers (OpenCV's
// drawing convention); forward is up (-row), ego right is right (+col).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/core/types.hpp>

#include "core/geometry.hpp"

namespace sd {

// Plane indices of the 15-plane BEV (channel-first).
namespace bev {
constexpr int kRoad = 0;
constexpr int kRoute = 1;
constexpr int kLane = 2;
constexpr int kVehicles = 3;     // 3..6, oldest first
constexpr int kPedestrians = 7;  // 7..10, oldest first
constexpr int kStopLines = 11;   // 11..14, oldest first
constexpr int kHistory = 4;      // history planes per dynamic class
constexpr int kNumPlanes = 15;
}  // namespace bev

struct BevSpec {
  int width = 192, height = 192;  // px
  double pixels_per_meter = 5.0;  // px/m
  int ego_col = 96;               // px, column of the ego box centre
  int ego_from_bottom = 40;       // px, ego centre above the bottom edge (row 152)
  // Per-tick history buffer indices of the 4 history planes (-1 = current tick), oldest first.
  std::array<int, bev::kHistory> history = {-16, -11, -6, -1};
  int route_points = 80;                    // dense route waypoints drawn (1 m apart)
  int route_width_px = 16;                  // px, route polyline thickness
  int stop_line_width_px = 6;               // px, stop line thickness
  int marking_width_px = 2;                 // px, lane marking thickness
  double light_distance = 50.0;             // m, signal stop lines drawn within this of the ego
  double object_range = 39.0;               // m, actors drawn within this of the ego (at that time)
  double pedestrian_scale = 2.0;            // pedestrian boxes drawn this many times larger
  double pedestrian_min_half_extent = 0.8;  // m, after scaling
  double stop_zone_length = 4.0;            // m of lane before a stop-sign stop line
  double red_light_distance = 18.0;         // m, gt_binary: "affected by a red light" range
  std::uint8_t marking_solid = 255, marking_broken = 120;
  std::uint8_t light_green = 80, light_yellow = 170, light_red = 255;
  std::uint8_t stop_zone_value = 255;
  double tile_size = 64.0;    // m, side of a cached static tile (world-aligned)
  int max_cached_tiles = 16;  // LRU capacity of the static tile cache

  int ego_row() const { return height - ego_from_bottom; }
  int plane_size() const { return width * height; }
  // Largest |history| offset: the ring buffer keeps at least this many ticks.
  int history_depth() const;
};

// Default spec (the paper's ROACH numbers).
inline BevSpec DefaultBevSpec() { return {}; }

// ROACH's layout at another size and resolution: the ego at the same place in metres (8 m
// above the bottom, centred) and line widths kept in metres (route 3.2 m, stop line 1.2 m,
// markings 0.4 m), each at least 1 px. E.g. 96 px at 2.5 px/m covers the same 38.4 m.
inline BevSpec ScaledBevSpec(int size, double pixels_per_meter) {
  BevSpec s;
  const double k = pixels_per_meter / s.pixels_per_meter;
  auto px = [&](int v) { return std::max(1, static_cast<int>(std::lround(v * k))); };
  s.width = s.height = size;
  s.pixels_per_meter = pixels_per_meter;
  s.ego_col = size / 2;
  s.ego_from_bottom = static_cast<int>(std::lround(8.0 * pixels_per_meter));
  s.route_width_px = px(s.route_width_px);
  s.stop_line_width_px = px(s.stop_line_width_px);
  s.marking_width_px = px(s.marking_width_px);
  return s;
}

// Map frame -> BEV pixels for one ego pose (cos/sin computed once).
class BevFrame {
 public:
  BevFrame(const BevSpec& spec, const Pose2& ego)
      : ex_(ego.x),
        ey_(ego.y),
        c_(std::cos(ego.yaw)),
        s_(std::sin(ego.yaw)),
        ppm_(spec.pixels_per_meter),
        col0_(spec.ego_col),
        row0_(spec.ego_row()) {}

  // Float pixel (x = col, y = row) of a map-frame point.
  cv::Point2f ToPixel(const Vec2& p) const {
    const double dx = p.x() - ex_, dy = p.y() - ey_;
    const double fwd = dx * c_ + dy * s_;    // m ahead
    const double right = dx * s_ - dy * c_;  // m to the right
    return {static_cast<float>(col0_ + ppm_ * right), static_cast<float>(row0_ - ppm_ * fwd)};
  }
  // Fixed-point pixel with `shift` fractional bits (for cv::fillPoly & co).
  cv::Point ToFixed(const Vec2& p, int shift) const {
    const cv::Point2f q = ToPixel(p);
    const float k = static_cast<float>(1 << shift);
    return {static_cast<int>(std::lround(q.x * k)), static_cast<int>(std::lround(q.y * k))};
  }
  // Map-frame point of a float pixel.
  Vec2 ToWorld(const cv::Point2f& px) const {
    const double right = (px.x - col0_) / ppm_, fwd = (row0_ - px.y) / ppm_;
    return {ex_ + fwd * c_ + right * s_, ey_ + fwd * s_ - right * c_};
  }
  double cos_yaw() const { return c_; }
  double sin_yaw() const { return s_; }

 private:
  double ex_, ey_, c_, s_, ppm_, col0_, row0_;
};

// Convenience form of BevFrame::ToPixel: float (col, row) of a map-frame point.
inline cv::Point2f WorldToPixel(const BevSpec& spec, const Pose2& ego, const Vec2& p) {
  return BevFrame(spec, ego).ToPixel(p);
}

inline int BevSpec::history_depth() const {
  int d = 1;
  for (int o : history) d = std::max(d, -o);
  return d;
}

}  // namespace sd
