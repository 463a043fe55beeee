// Tests for core/geometry: angles, frames, boxes, polylines, polygons, bounds.
#include "core/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sd {
namespace {

TEST(Geometry, WrapAngleRange) {
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);  // (-pi, pi]
  EXPECT_NEAR(WrapAngle(kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  for (double a = -20; a < 20; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2 * kPi), 0.0, 1e-9);
  }
}

TEST(Geometry, FrameRoundTrip) {
  const Pose2 f{10, -5, 0.7};
  const Vec2 p(3.5, 8.25);
  const Vec2 q = ToFrame(f, p);
  const Vec2 back = FromFrame(f, q);
  EXPECT_NEAR(back.x(), p.x(), 1e-12);
  EXPECT_NEAR(back.y(), p.y(), 1e-12);
  // A point straight ahead / to the left of a yaw=90deg pose.
  const Pose2 north{0, 0, kPi / 2};
  const Vec2 ahead = ToFrame(north, Vec2(0, 2));
  EXPECT_NEAR(ahead.x(), 2, 1e-12);
  EXPECT_NEAR(ahead.y(), 0, 1e-12);
  const Vec2 left = ToFrame(north, Vec2(-3, 0));
  EXPECT_NEAR(left.x(), 0, 1e-12);
  EXPECT_NEAR(left.y(), 3, 1e-12);
  EXPECT_NEAR(north.left().x(), -1, 1e-12);
  EXPECT_NEAR(north.forward().y(), 1, 1e-12);
}

TEST(Geometry, BoxCornersCounterClockwiseFromFrontLeft) {
  const OrientedBox b{{1, 2}, 0, 2, 1};
  const auto c = b.Corners();
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].x(), 3, 1e-12);
  EXPECT_NEAR(c[0].y(), 3, 1e-12);
  EXPECT_NEAR(c[1].x(), -1, 1e-12);
  EXPECT_NEAR(c[2].y(), 1, 1e-12);
  double area2 = 0;  // shoelace: positive for CCW
  for (int i = 0; i < 4; ++i) {
    const Vec2& p = c[i];
    const Vec2& q = c[(i + 1) % 4];
    area2 += p.x() * q.y() - q.x() * p.y();
  }
  EXPECT_NEAR(area2 / 2, 8.0, 1e-12);
}

TEST(Geometry, BoxesOverlapSeparatingAxis) {
  const OrientedBox a{{0, 0}, 0, 2, 1};
  EXPECT_TRUE(BoxesOverlap(a, {{3.9, 0}, 0, 2, 1}));
  EXPECT_FALSE(BoxesOverlap(a, {{4.1, 0}, 0, 2, 1}));
  EXPECT_TRUE(BoxesOverlap(a, {{4.0, 0}, 0, 2, 1}));  // touching
  // Diamond near the corner: axis-aligned bounds overlap but the boxes do not.
  const OrientedBox d{{3.2, 2.2}, kPi / 4, 1, 1};
  EXPECT_FALSE(BoxesOverlap(a, d));
  EXPECT_FALSE(BoxesOverlap(d, a));
  const OrientedBox d2{{2.6, 1.6}, kPi / 4, 1, 1};
  EXPECT_TRUE(BoxesOverlap(a, d2));
}

TEST(Geometry, ProjectionSignedLateralAndArcLength) {
  const Polyline l{{0, 0}, {10, 0}, {10, 10}};
  EXPECT_NEAR(PolylineLength(l), 20, 1e-12);
  const auto cum = CumulativeLength(l);
  ASSERT_EQ(cum.size(), 3u);
  EXPECT_NEAR(cum[2], 20, 1e-12);
  auto pr = ProjectOntoPolyline(l, {4, 2});
  EXPECT_NEAR(pr.s, 4, 1e-12);
  EXPECT_NEAR(pr.lateral, 2, 1e-12);  // left of +x travel
  EXPECT_EQ(pr.segment, 0u);
  pr = ProjectOntoPolyline(l, {12, 5});
  EXPECT_NEAR(pr.s, 15, 1e-12);
  EXPECT_NEAR(pr.lateral, -2, 1e-12);  // right of +y travel
  EXPECT_EQ(pr.segment, 1u);
  EXPECT_NEAR(pr.distance(), 2, 1e-12);
  pr = ProjectOntoPolyline(l, {-3, 4});  // before the start: clamps to the first vertex
  EXPECT_NEAR(pr.s, 0, 1e-12);
  EXPECT_NEAR(pr.distance(), 5, 1e-12);
}

TEST(Geometry, PoseAtArcLengthClamps) {
  const Polyline l{{0, 0}, {10, 0}, {10, 10}};
  Pose2 p = PoseAtArcLength(l, 15);
  EXPECT_NEAR(p.x, 10, 1e-12);
  EXPECT_NEAR(p.y, 5, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2, 1e-12);
  p = PoseAtArcLength(l, 100);
  EXPECT_NEAR(p.y, 10, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2, 1e-12);
  p = PoseAtArcLength(l, -1);
  EXPECT_NEAR(p.x, 0, 1e-12);
  EXPECT_NEAR(p.yaw, 0, 1e-12);
}

TEST(Geometry, ResampleKeepsEndsAndSpacing) {
  const Polyline l{{0, 0}, {10, 0}, {10, 5.5}};
  const Polyline r = ResamplePolyline(l, 1.0);
  ASSERT_EQ(r.size(), 17u);  // 0..15 then the end at 15.5
  EXPECT_NEAR((r.front() - l.front()).norm(), 0, 1e-12);
  EXPECT_NEAR((r.back() - l.back()).norm(), 0, 1e-12);
  for (std::size_t i = 1; i + 1 < r.size(); ++i) {
    EXPECT_NEAR(ProjectOntoPolyline(l, r[i]).s, static_cast<double>(i), 1e-9);
    EXPECT_NEAR(ProjectOntoPolyline(l, r[i]).distance(), 0, 1e-9);
  }
}

TEST(Geometry, OffsetPolylineMitred) {
  const Polyline l{{0, 0}, {10, 0}, {10, 10}};
  const Polyline o = OffsetPolyline(l, 1.0);  // left = inner side of this left turn
  ASSERT_EQ(o.size(), 3u);
  EXPECT_NEAR(o[0].y(), 1, 1e-12);
  EXPECT_NEAR(o[1].x(), 9, 1e-12);  // mitre corner of the inner side
  EXPECT_NEAR(o[1].y(), 1, 1e-12);
  EXPECT_NEAR(o[2].x(), 9, 1e-12);
  const Polyline r = OffsetPolyline(l, -1.0);
  EXPECT_NEAR(r[1].x(), 11, 1e-12);
  EXPECT_NEAR(r[1].y(), -1, 1e-12);
  // A hairpin exceeds the mitre limit: bevelled, no point far from its vertex.
  const Polyline hp{{0, 0}, {10, 0}, {0, 0.1}};
  for (double off : {1.0, -1.0}) {
    const Polyline h = OffsetPolyline(hp, off);
    EXPECT_GE(h.size(), 3u);
    for (const Vec2& p : h) {
      double nearest = 1e9;
      for (const Vec2& v : hp) nearest = std::min(nearest, (p - v).norm());
      EXPECT_LE(nearest, 4.0 + 1e-9);  // mitre limit 4 x |offset|
    }
  }
}

TEST(Geometry, StripPolygonContainsCentre) {
  const Polyline c{{0, 0}, {10, 0}, {20, 5}};
  const Polyline poly = StripPolygon(c, 3.0);
  EXPECT_EQ(poly.size(), 6u);
  EXPECT_TRUE(PointInPolygon(poly, {5, 0}));
  EXPECT_TRUE(PointInPolygon(poly, {5, 1.4}));
  EXPECT_FALSE(PointInPolygon(poly, {5, 1.6}));
  EXPECT_FALSE(PointInPolygon(poly, {5, -1.6}));
  EXPECT_TRUE(PointInPolygon(poly, {15, 2.5}));
  EXPECT_FALSE(PointInPolygon(poly, {25, 5}));
}

TEST(Geometry, BoundsOps) {
  const Bounds b = Bounds::Of({{1, 2}, {-3, 5}, {4, -1}});
  EXPECT_EQ(b.min, Vec2(-3, -1));
  EXPECT_EQ(b.max, Vec2(4, 5));
  EXPECT_TRUE(b.Contains({0, 0}));
  EXPECT_FALSE(b.Contains({4.1, 0}));
  EXPECT_TRUE(b.Intersects(Bounds{{4, 5}, {6, 6}}));
  EXPECT_FALSE(b.Intersects(Bounds{{4.5, 0}, {6, 6}}));
}

}  // namespace
}  // namespace sd
