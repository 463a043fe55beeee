#include "core/feasible_path.hpp"

#include <algorithm>
#include <cmath>

namespace sd {
namespace {

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Menger curvature of three points (1/m, + = left turn); 0 for coincident points.
double Menger(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double denom = (b - a).norm() * (c - b).norm() * (c - a).norm();
  return denom > 1e-9 ? 2.0 * Cross(b - a, c - a) / denom : 0.0;
}

// Relaxes the open window (lo, hi) of `path` until its bends are no tighter than the limit:
// each point bent too sharply (curvature through its two neighbours) moves halfway towards
// their midpoint, which bends its neighbours the same way, so the turn spreads outwards along
// the path as far as it must. Every point stays within max_shift of `original`.
void RoundWindow(const std::vector<RouteWaypoint>& original, int lo, int hi, const FeasiblePathConfig& config,
                 std::vector<RouteWaypoint>& path) {
  const double limit = 1.0 / config.min_radius;
  for (int it = 0; it < config.max_iterations; ++it) {
    bool moved = false;
    for (int k = lo + 1; k < hi; ++k) {
      const Vec2& a = path[k - 1].position;
      const Vec2& c = path[k + 1].position;
      if (std::abs(Menger(a, path[k].position, c)) <= limit) continue;
      Vec2 shift = 0.5 * (path[k].position + 0.5 * (a + c)) - original[k].position;
      if (shift.norm() > config.max_shift) shift *= config.max_shift / shift.norm();
      moved = moved || (original[k].position + shift - path[k].position).squaredNorm() > 1e-12;
      path[k].position = original[k].position + shift;
    }
    if (!moved) break;
  }
  for (int k = std::max(lo, 1); k <= hi && k + 1 < static_cast<int>(path.size()); ++k) {
    const Vec2 d = path[k + 1].position - path[k - 1].position;
    if (d.squaredNorm() > 1e-12) path[k].yaw = std::atan2(d.y(), d.x());
  }
}

// The first index at or after route s `s`, searching from `from` in direction `step`.
int IndexAt(const std::vector<RouteWaypoint>& wps, int from, double s, int step) {
  const int n = static_cast<int>(wps.size());
  int k = from;
  while (k + step >= 0 && k + step < n && (step < 0 ? wps[k + step].s >= s : wps[k + step].s <= s)) k += step;
  return k;
}

}  // namespace

double PathCurvature(const std::vector<RouteWaypoint>& wps, int k) {
  const int n = static_cast<int>(wps.size());
  if (k < 2 || k + 2 >= n) return 0.0;
  return Menger(wps[k - 2].position, wps[k].position, wps[k + 2].position);
}

std::vector<RouteWaypoint> FeasiblePath(const std::vector<RouteWaypoint>& wps, const FeasiblePathConfig& config) {
  std::vector<RouteWaypoint> path = wps;
  const int n = static_cast<int>(wps.size());
  const double trigger = 1.0 / std::min(config.trigger_radius, config.min_radius);
  // Curvature counted towards the rounded side (+), or either way when turn_side is 0.
  const auto bend = [&](int k) {
    const double c = PathCurvature(wps, k);
    return config.turn_side == 0 ? std::abs(c) : c * config.turn_side;
  };
  for (int k = 2; k + 2 < n; ++k) {
    if (bend(k) <= trigger) continue;
    int last = k;
    while (last + 3 < n && bend(last + 1) > trigger) ++last;
    const int lo = IndexAt(wps, k, wps[k].s - config.margin, -1);
    const int hi = IndexAt(wps, last, wps[last].s + config.margin, +1);
    RoundWindow(wps, lo, hi, config, path);
    k = last;
  }
  return path;
}

}  // namespace sd
