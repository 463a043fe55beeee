// Plane geometry in the map frame: poses, oriented boxes (SAT overlap), polylines
// (projection, arc-length sampling, offsets) and polygons. Metres and radians throughout.
#include "core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sd {

double WrapAngle(double a) {
  if (!std::isfinite(a)) return a;
  if (a > -kPi && a <= kPi) return a;        // already wrapped: keep it bit-exact
  double r = std::fmod(a + kPi, 2.0 * kPi);  // (-2pi, 2pi)
  if (r <= 0) r += 2.0 * kPi;                // (0, 2pi]
  return r - kPi;                            // (-pi, pi]
}

Vec2 Pose2::forward() const { return {std::cos(yaw), std::sin(yaw)}; }
Vec2 Pose2::left() const { return {-std::sin(yaw), std::cos(yaw)}; }

Vec2 ToFrame(const Pose2& frame, const Vec2& p) {
  const Vec2 d = p - frame.position();
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Vec2 FromFrame(const Pose2& frame, const Vec2& q) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  return {frame.x + c * q.x() - s * q.y(), frame.y + s * q.x() + c * q.y()};
}

std::vector<Vec2> OrientedBox::Corners() const {
  const Vec2 f(std::cos(yaw), std::sin(yaw));
  const Vec2 l(-f.y(), f.x());
  const Vec2 a = f * half_length, b = l * half_width;
  return {center + a + b, center - a + b, center - a - b, center + a - b};
}

namespace {
// Half extent of box `b` projected onto unit axis `n`.
double Radius(const OrientedBox& b, const Vec2& n) {
  const Vec2 f(std::cos(b.yaw), std::sin(b.yaw));
  const Vec2 l(-f.y(), f.x());
  return b.half_length * std::abs(f.dot(n)) + b.half_width * std::abs(l.dot(n));
}

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const Vec2 d = b.center - a.center;
  const Vec2 axes[4] = {{std::cos(a.yaw), std::sin(a.yaw)},
                        {-std::sin(a.yaw), std::cos(a.yaw)},
                        {std::cos(b.yaw), std::sin(b.yaw)},
                        {-std::sin(b.yaw), std::cos(b.yaw)}};
  constexpr double kEps = 1e-12;
  for (const Vec2& n : axes) {
    if (std::abs(d.dot(n)) > Radius(a, n) + Radius(b, n) + kEps) return false;
  }
  return true;
}

double PolylineLength(const Polyline& line) {
  double len = 0;
  for (std::size_t i = 1; i < line.size(); ++i) len += (line[i] - line[i - 1]).norm();
  return len;
}

std::vector<double> CumulativeLength(const Polyline& line) {
  std::vector<double> cum(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) {
    cum[i] = cum[i - 1] + (line[i] - line[i - 1]).norm();
  }
  return cum;
}

PolylineProjection ProjectOntoPolyline(const Polyline& line, const Vec2& p) {
  PolylineProjection best;
  if (line.empty()) return best;
  if (line.size() == 1) {
    best.foot = line[0];
    best.lateral = (p - line[0]).norm();
    return best;
  }
  double best_d2 = std::numeric_limits<double>::infinity();
  double s0 = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i], ab = line[i + 1] - line[i];
    const double len2 = ab.squaredNorm();
    const double len = std::sqrt(len2);
    double t = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 foot = a + t * ab;
    const double d2 = (p - foot).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.s = s0 + t * len;
      best.segment = i;
      best.foot = foot;
      const double dist = std::sqrt(d2);
      // Sign from the segment direction; at a shared vertex use the segment chosen.
      const double side = len > 0 ? Cross(ab, p - a) : 0.0;
      best.lateral = side < 0 ? -dist : dist;
    }
    s0 += len;
  }
  return best;
}

Pose2 PoseAtArcLength(const Polyline& line, double s) {
  Pose2 pose;
  if (line.empty()) return pose;
  if (line.size() == 1) {
    pose.x = line[0].x();
    pose.y = line[0].y();
    return pose;
  }
  s = std::max(0.0, s);
  double s0 = 0;
  // Last non-degenerate segment for the heading at/after the end.
  std::size_t last = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 ab = line[i + 1] - line[i];
    const double len = ab.norm();
    if (len <= 0) continue;
    last = i;
    if (s <= s0 + len) {
      const Vec2 q = line[i] + ab * ((s - s0) / len);
      return {q.x(), q.y(), std::atan2(ab.y(), ab.x())};
    }
    s0 += len;
  }
  const Vec2 ab = line[last + 1] - line[last];
  return {line.back().x(), line.back().y(), std::atan2(ab.y(), ab.x())};
}

Polyline ResamplePolyline(const Polyline& line, double spacing) {
  if (line.size() < 2 || !(spacing > 0)) return line;
  const double total = PolylineLength(line);
  Polyline out;
  out.push_back(line.front());
  const auto n = static_cast<long>(std::floor(total / spacing));
  std::size_t seg = 0;
  double seg_start = 0;
  for (long k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) * spacing;
    if (s >= total - 1e-9) break;
    while (seg + 1 < line.size() - 1 && seg_start + (line[seg + 1] - line[seg]).norm() < s) {
      seg_start += (line[seg + 1] - line[seg]).norm();
      ++seg;
    }
    const Vec2 ab = line[seg + 1] - line[seg];
    const double len = ab.norm();
    const double t = len > 0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(line[seg] + t * ab);
  }
  out.push_back(line.back());
  return out;
}

Polyline OffsetPolyline(const Polyline& line, double offset) {
  // Drop consecutive duplicates so every segment has a direction.
  Polyline pts;
  for (const Vec2& p : line) {
    if (pts.empty() || (p - pts.back()).squaredNorm() > 1e-18) pts.push_back(p);
  }
  if (pts.size() < 2) return pts;
  auto normal = [&](std::size_t i) {  // left unit normal of segment i
    const Vec2 d = (pts[i + 1] - pts[i]).normalized();
    return Vec2(-d.y(), d.x());
  };
  constexpr double kMitreLimit = 4.0;  // max mitre length / |offset|
  Polyline out;
  out.reserve(pts.size());
  out.push_back(pts[0] + offset * normal(0));
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec2 n0 = normal(i - 1), n1 = normal(i);
    const Vec2 m = n0 + n1;
    const double mn = m.norm();
    if (mn < 1e-9) {  // reversal: keep both offsets
      out.push_back(pts[i] + offset * n0);
      out.push_back(pts[i] + offset * n1);
      continue;
    }
    const Vec2 mu = m / mn;
    const double cos_half = mu.dot(n0);  // cos of half the turn angle, in (0, 1]
    if (cos_half * kMitreLimit < 1.0) {  // bevel: too sharp for a mitre
      out.push_back(pts[i] + offset * n0);
      out.push_back(pts[i] + offset * n1);
    } else {
      out.push_back(pts[i] + (offset / cos_half) * mu);
    }
  }
  out.push_back(pts.back() + offset * normal(pts.size() - 2));
  return out;
}

Polyline StripPolygon(const Polyline& centre, double width) {
  Polyline left = OffsetPolyline(centre, 0.5 * width);
  const Polyline right = OffsetPolyline(centre, -0.5 * width);
  left.insert(left.end(), right.rbegin(), right.rend());
  return left;
}

bool PointInPolygon(const Polyline& polygon, const Vec2& p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool Bounds::Contains(const Vec2& p) const {
  return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

bool Bounds::Intersects(const Bounds& o) const {
  return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() && o.min.y() <= max.y();
}

void Bounds::Extend(const Vec2& p) {
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

Bounds Bounds::Of(const Polyline& pts) {
  Bounds b;
  if (pts.empty()) return b;
  b.min = b.max = pts[0];
  for (const Vec2& p : pts) b.Extend(p);
  return b;
}

}  // namespace sd
