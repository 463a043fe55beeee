#include "render/camera/static_scene.hpp"

#include <cmath>

#include "render/camera/scenery_placer.hpp"
#include "render/camera/signal_heads.hpp"

namespace sd {
namespace {

constexpr Rgb kAsphalt{62, 62, 66}, kWhitePaint{215, 215, 210}, kYellowPaint{215, 175, 50};
constexpr Rgb kPavement{150, 146, 138}, kKerb{170, 168, 162}, kGrass{78, 104, 52};
constexpr double kPieceLength = 12.0;  // m: long strips are cut so they bin into tiles

Vec2 Mid(const Polyline& p) { return 0.5 * (p.front() + p.back()); }

// Grass tiles over `area` (the town and 160 m around it, clipped to the build's area).
void AddTerrain(const Bounds& area, SceneTiles& tiles) {
  const double t = tiles.tile_size();
  const int i0 = static_cast<int>(std::floor(area.min.x() / t));
  const int i1 = static_cast<int>(std::ceil(area.max.x() / t)) - 1;
  const int j0 = static_cast<int>(std::floor(area.min.y() / t));
  const int j1 = static_cast<int>(std::ceil(area.max.y() / t)) - 1;
  const Vec2 o = tiles.origin();
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const Vec2 a(i * t, j * t);
      MeshBuilder& m = tiles.For(a + Vec2(0.5 * t, 0.5 * t));
      m.Set(kGrass, semantic::kTerrain);
      auto p = [&](double x, double y) {
        return Eigen::Vector3f(static_cast<float>(x - o.x()), static_cast<float>(y - o.y()), -0.03f);
      };
      m.Quad(p(a.x(), a.y()), p(a.x() + t, a.y()), p(a.x() + t, a.y() + t), p(a.x(), a.y() + t));
    }
}

void AddRoads(const RoadMap& map, const SceneSelection& sel, SceneTiles& tiles) {
  const Vec2 o = tiles.origin();
  for (int k : sel.lanes) {
    const Lane& lane = map.lanes[k];
    if (!lane.drivable || lane.shape.size() < 2) continue;
    for (const Polyline& piece : SplitPolyline(lane.shape, kPieceLength)) {
      MeshBuilder& m = tiles.For(Mid(piece));
      m.Set(kAsphalt, semantic::kRoad, material::kRoad);
      m.Strip(piece, lane.width + 0.05, o, 0.0f);
    }
  }
  for (int k : sel.junctions) {
    const Junction& j = map.junctions[k];
    if (j.polygon.size() < 3 || j.type == JunctionType::Internal) continue;
    MeshBuilder& m = tiles.For(j.center);
    m.Set(kAsphalt, semantic::kRoad, material::kRoad);
    m.PolygonFan(j.polygon, o, 0.0f);
  }
}

void AddMarkings(const RoadMap& map, const SceneSelection& sel, SceneTiles& tiles) {
  const Vec2 o = tiles.origin();
  for (int k : sel.markings) {
    const LaneMarking& mk = map.markings[k];
    const Rgb color = mk.color == MarkingColor::Yellow ? kYellowPaint : kWhitePaint;
    if (mk.type == MarkingType::Solid) {
      for (const Polyline& piece : SplitPolyline(mk.line, kPieceLength)) {
        MeshBuilder& m = tiles.For(Mid(piece), SceneLayer::kDetail);
        m.Set(color, semantic::kLaneMarking);
        m.Strip(piece, 0.15, o, kMarkingZ);
      }
      continue;
    }
    // Broken: 3 m dashes every 9 m.
    for (const Polyline& piece : SplitPolyline(mk.line, 9.0)) {
      if (PolylineLength(piece) < 1.0) continue;
      const Polyline dash = SplitPolyline(piece, 3.0).front();
      MeshBuilder& m = tiles.For(Mid(dash), SceneLayer::kDetail);
      m.Set(color, semantic::kLaneMarking);
      m.Strip(dash, 0.15, o, kMarkingZ);
    }
  }
  for (int k : sel.stop_lines) {
    const StopLine& sl = map.stop_lines[k];
    const Vec2 f(std::cos(sl.heading), std::sin(sl.heading));
    MeshBuilder& m = tiles.For(sl.center(), SceneLayer::kDetail);
    m.Set(kWhitePaint, semantic::kLaneMarking);
    m.Strip({sl.right - 0.25 * f, sl.left - 0.25 * f}, 0.4, o, kMarkingZ);
  }
}

void AddSidewalks(const RoadMap& map, const SceneSelection& sel, SceneTiles& tiles) {
  const Vec2 o = tiles.origin();
  for (int k : sel.lanes) {
    const Lane& lane = map.lanes[k];
    if (!lane.pedestrian || lane.drivable || lane.shape.size() < 2 || lane.edge < 0) continue;
    const EdgeKind kind = map.edges[lane.edge].kind;
    if (kind == EdgeKind::WalkingArea) {
      MeshBuilder& m = tiles.For(Bounds::Of(lane.shape).min * 0.5 + Bounds::Of(lane.shape).max * 0.5);
      m.Set(kPavement, semantic::kSidewalk);
      m.PolygonFan(lane.shape, o, kKerbHeight);
      continue;
    }
    if (kind != EdgeKind::Normal) continue;
    for (const Polyline& piece : SplitPolyline(lane.shape, kPieceLength)) {
      MeshBuilder& m = tiles.For(Mid(piece));
      m.Set(kPavement, semantic::kSidewalk);
      m.Strip(piece, lane.width, o, kKerbHeight);
      m.Set(kKerb, semantic::kSidewalk);
      Polyline left = OffsetPolyline(piece, 0.5 * lane.width), right = OffsetPolyline(piece, -0.5 * lane.width);
      // Kerb faces: the left side faces the road (left of the walking direction), the right
      // side the terrain behind.
      Polyline left_rev(left.rbegin(), left.rend());
      m.Wall(left_rev, o, -0.03f, kKerbHeight);
      m.Wall(right, o, -0.03f, kKerbHeight);
    }
  }
}

void AddCrossings(const RoadMap& map, const SceneSelection& sel, SceneTiles& tiles) {
  const Vec2 o = tiles.origin();
  for (int k : sel.crossings) {
    const Crossing& c = map.crossings[k];
    if (c.shape.size() < 2) continue;
    const double len = PolylineLength(c.shape);
    MeshBuilder& m = tiles.For(Mid(c.shape), SceneLayer::kDetail);
    m.Set(kWhitePaint, semantic::kCrossing);
    // Stripes 0.5 m wide every 1 m across the crossing, each spanning its width.
    for (double s = 0.75; s + 0.5 < len - 0.5; s += 1.0) {
      const Pose2 a = PoseAtArcLength(c.shape, s), b = PoseAtArcLength(c.shape, s + 0.5);
      const Vec2 l = a.left() * (0.5 * (c.width - 0.4));
      auto p = [&](const Vec2& q) {
        return Eigen::Vector3f(static_cast<float>(q.x() - o.x()), static_cast<float>(q.y() - o.y()), kMarkingZ);
      };
      // A stripe's long axis runs along the road (perpendicular to the crossing line).
      m.Quad(p(a.position() - l), p(b.position() - l), p(b.position() + l), p(a.position() + l));
    }
  }
}

Bounds Grown(const Bounds& b, double m) { return Bounds{b.min - Vec2(m, m), b.max + Vec2(m, m)}; }

Bounds Clipped(const Bounds& a, const Bounds& b) { return Bounds{a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)}; }

// Everything the builders add inside `keep` (all of the town when null) from `sel`.
StaticScene Build(const RoadMap& map, const CameraConfig& config, const SceneSelection& sel, const Bounds* keep,
                  double occupancy_margin) {
  StaticScene scene;
  scene.origin = SceneOrigin(map);
  scene.tile_size = kSceneTileSize;
  SceneTiles tiles(scene.origin, scene.tile_size);
  const Bounds terrain = Grown(map.bounds, 160.0);
  if (keep) tiles.KeepOnly(*keep);
  AddTerrain(keep ? Clipped(terrain, *keep) : terrain, tiles);
  AddRoads(map, sel, tiles);
  AddMarkings(map, sel, tiles);
  AddSidewalks(map, sel, tiles);
  AddCrossings(map, sel, tiles);
  AddSignalHeads(map, sel, config, tiles, scene.heads);
  AddScenery(map, sel, config, Grown(keep ? *keep : map.bounds, occupancy_margin), tiles, scene.street_lights);
  tiles.Finish(scene.vertices, scene.tiles);
  return scene;
}

}  // namespace

Vec2 SceneOrigin(const RoadMap& map) {
  return Vec2(std::round(0.5 * (map.bounds.min.x() + map.bounds.max.x())),
              std::round(0.5 * (map.bounds.min.y() + map.bounds.max.y())));
}

StaticScene BuildStaticScene(const RoadMap& map, const CameraConfig& config) {
  return Build(map, config, SelectAll(map), nullptr, 200.0);
}

StaticScene BuildStaticScene(const RoadMap& map, const CameraConfig& config, const Bounds& area,
                             const SceneSelection& sel, double occupancy_margin) {
  return Build(map, config, sel, &area, occupancy_margin);
}

}  // namespace sd
