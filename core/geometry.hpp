// Plane geometry in the map frame (SUMO's x east / y north, metres, double precision):
// poses, oriented boxes, polylines and polygons. Angles are radians, counter-clockwise
// from +x. Ego-relative quantities (BEV, networks) are converted to float by callers.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace sd {

using Vec2 = Eigen::Vector2d;
using Polyline = std::vector<Vec2>;

constexpr double kPi = 3.14159265358979323846;
// Degrees <-> radians, the one definition (config keys ending in _deg, SUMO's angles).
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
double WrapAngle(double a);

// A planar pose: position (m, map frame) and heading (rad, CCW from +x).
struct Pose2 {
  double x = 0, y = 0, yaw = 0;
  Vec2 position() const { return {x, y}; }
  Vec2 forward() const;  // unit vector along yaw
  Vec2 left() const;     // unit vector 90 deg CCW of yaw
};

// Point p expressed in the frame of `frame` (x forward, y left), metres.
Vec2 ToFrame(const Pose2& frame, const Vec2& p);
// Point q given in the frame of `frame` back into the map frame.
Vec2 FromFrame(const Pose2& frame, const Vec2& q);

// A rectangle: centre (m), heading (rad), half length along heading, half width across.
struct OrientedBox {
  Vec2 center{0, 0};
  double yaw = 0;
  double half_length = 0, half_width = 0;
  // Corners in counter-clockwise order starting front-left.
  std::vector<Vec2> Corners() const;
};

// Separating-axis overlap test of two oriented boxes (touching counts as overlap).
bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b);

// Result of projecting a point onto a polyline.
struct PolylineProjection {
  double s = 0;             // arc length of the foot point from the polyline start, m
  double lateral = 0;       // signed distance, + = left of the direction of travel, m
  std::size_t segment = 0;  // index of the segment holding the foot point
  Vec2 foot{0, 0};          // foot point, map frame
  double distance() const { return lateral < 0 ? -lateral : lateral; }
};

double PolylineLength(const Polyline& line);
// Cumulative arc length at each vertex (first is 0).
std::vector<double> CumulativeLength(const Polyline& line);
// Closest point of the polyline to p. Requires at least two vertices.
PolylineProjection ProjectOntoPolyline(const Polyline& line, const Vec2& p);
// Point and heading at arc length s (clamped to [0, length]).
Pose2 PoseAtArcLength(const Polyline& line, double s);
// Points every `spacing` metres along the line (first and last vertex kept).
Polyline ResamplePolyline(const Polyline& line, double spacing);
// Parallel line at `offset` metres to the left (+) or right (-), mitred at vertices.
Polyline OffsetPolyline(const Polyline& line, double offset);
// Closed polygon of a strip of total `width` around a centreline (left side then right side reversed).
Polyline StripPolygon(const Polyline& centre, double width);

bool PointInPolygon(const Polyline& polygon, const Vec2& p);

// Axis-aligned bounding box.
struct Bounds {
  Vec2 min{0, 0}, max{0, 0};
  bool Contains(const Vec2& p) const;
  bool Intersects(const Bounds& o) const;
  void Extend(const Vec2& p);
  static Bounds Of(const Polyline& pts);
};

}  // namespace sd
