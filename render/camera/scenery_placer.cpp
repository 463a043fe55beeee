#include "render/camera/scenery_placer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "render/camera/static_scene.hpp"

namespace sd {
namespace {

constexpr Rgb kTrunk{88, 64, 42}, kLampPole{90, 92, 96}, kLampHead{235, 225, 190}, kBench{110, 80, 50};
constexpr Rgb kBin{50, 70, 55}, kHydrant{170, 40, 30}, kWindow{50, 62, 78}, kRoof{90, 86, 82};
constexpr Rgb kFacades[] = {{176, 160, 140}, {150, 110, 90}, {200, 190, 170}, {130, 128, 124}, {182, 150, 120},
                            {160, 168, 176}, {120, 90, 80},  {210, 200, 185}, {145, 150, 140}, {190, 175, 160}};
constexpr Rgb kCrowns[] = {{58, 96, 40}, {70, 110, 46}, {48, 84, 36}, {82, 112, 50}};

// 1 m occupancy grid over the map: non-zero where nothing may be placed.
class Occupancy {
 public:
  explicit Occupancy(const Bounds& b) : x0_(b.min.x()), y0_(b.min.y()) {
    grid_ = cv::Mat::zeros(static_cast<int>(b.max.y() - y0_) + 1, static_cast<int>(b.max.x() - x0_) + 1, CV_8U);
  }
  void Fill(const Polyline& poly) {
    if (poly.size() < 3) return;
    std::vector<cv::Point> pts;
    for (const Vec2& p : poly) pts.emplace_back(Cell(p));
    cv::fillPoly(grid_, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255));
  }
  void FillStrip(const Polyline& centre, double width) {
    for (const Polyline& piece : SplitPolyline(centre, 20.0)) Fill(StripPolygon(piece, width));
  }
  void FillBox(const OrientedBox& b) {
    const auto c = b.Corners();
    Fill(Polyline(c.begin(), c.end()));
  }
  bool Free(const OrientedBox& b) const {
    const Vec2 f(std::cos(b.yaw), std::sin(b.yaw)), l(-std::sin(b.yaw), std::cos(b.yaw));
    for (double s = -b.half_length; s <= b.half_length + 1e-9; s += std::max(0.5, b.half_length / 8))
      for (double t = -b.half_width; t <= b.half_width + 1e-9; t += std::max(0.5, b.half_width / 8)) {
        const cv::Point c = Cell(b.center + f * s + l * t);
        if (c.x < 0 || c.y < 0 || c.x >= grid_.cols || c.y >= grid_.rows || grid_.at<std::uint8_t>(c)) return false;
      }
    return true;
  }

 private:
  cv::Point Cell(const Vec2& p) const {
    return {static_cast<int>(std::floor(p.x() - x0_)), static_cast<int>(std::floor(p.y() - y0_))};
  }
  double x0_, y0_;
  cv::Mat grid_;
};

Occupancy BuildOccupancy(const RoadMap& map, const SceneSelection& sel, const Bounds& area) {
  Occupancy occ(area);
  for (int k : sel.lanes) {
    const Lane& lane = map.lanes[k];
    if (lane.shape.size() < 2) continue;
    const bool walk_area = lane.edge >= 0 && map.edges[lane.edge].kind == EdgeKind::WalkingArea;
    if (walk_area)
      occ.Fill(lane.shape);
    else if (lane.drivable || lane.pedestrian)
      occ.FillStrip(lane.shape, lane.width + 1.0);
  }
  for (int k : sel.junctions) occ.Fill(map.junctions[k].polygon);
  for (int k : sel.crossings) occ.FillStrip(map.crossings[k].shape, map.crossings[k].width + 1.0);
  return occ;
}

Eigen::Vector3f Rel(const Vec2& p, const Vec2& o, float z) {
  return {static_cast<float>(p.x() - o.x()), static_cast<float>(p.y() - o.y()), z};
}

void AddBuilding(MeshBuilder& m, const OrientedBox& b, float height, Rgb color, bool windows, const Vec2& o,
                 std::mt19937_64& rng) {
  m.Set(color, semantic::kBuilding);
  m.Box(b.center, b.yaw, b.half_length, b.half_width, -0.03f, height, o);
  if (!windows) return;
  m.Set(kRoof, semantic::kBuilding);
  m.Box(b.center, b.yaw, b.half_length * 0.6, b.half_width * 0.6, height, height + 0.8f, o);
  // Windows on the facade facing the road (the box's left side: the road is left of the placer's
  // boundary), per floor.
  const Vec2 f(std::cos(b.yaw), std::sin(b.yaw)), l(-std::sin(b.yaw), std::cos(b.yaw));
  const Vec2 face = b.center + l * (b.half_width + 0.03);
  m.Set(kWindow, semantic::kBuilding, material::kGlass);
  const int floors = static_cast<int>(height / 3.0);
  const int bays = static_cast<int>(2 * b.half_length / 3.0);
  for (int fl = 0; fl < floors; ++fl)
    for (int k = 0; k < bays; ++k) {
      const double s = -b.half_length + 1.5 + 3.0 * k;
      const float z0 = 1.0f + 3.0f * fl, z1 = z0 + 1.5f;
      const Vec2 a = face + f * (s - 0.7), c = face + f * (s + 0.7);
      m.Quad(Rel(c, o, z0), Rel(a, o, z0), Rel(a, o, z1), Rel(c, o, z1));
    }
  (void)rng;
}

void AddTree(MeshBuilder& m, const Vec2& p, const Vec2& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float trunk = 2.0f + 1.5f * u(rng), crown = 1.6f + 1.2f * u(rng);
  m.Set(kTrunk, semantic::kVegetation);
  m.Prism(Rel(p, o, 0.0f), 0.18f, 0.12f, trunk + 0.5f, 4, false);
  m.Set(kCrowns[rng() % 4], semantic::kVegetation);
  m.Blob(Rel(p, o, trunk + crown * 0.6f), crown, crown * 1.1f);
}

// Pole on the boundary with an arm over the road (towards `road_dir`) that ends in the lamp,
// bulb at 6.4 m. Returns the bulb.
Eigen::Vector3d AddStreetLamp(MeshBuilder& m, const Vec2& p, const Vec2& road_dir, const Vec2& o, int sides) {
  m.Set(kLampPole, semantic::kPole);
  m.Prism(Rel(p, o, 0.0f), 0.09f, 0.07f, 6.7f, sides, false);
  const Vec2 end = p + road_dir * 1.6;
  m.Set(kLampHead, semantic::kPole, material::kStreetLamp);
  m.Box(0.5 * (p + end), std::atan2(road_dir.y(), road_dir.x()), 0.85, 0.12, 6.45f, 6.65f, o);
  return {end.x(), end.y(), 6.4};
}

}  // namespace

void AddScenery(const RoadMap& map, const SceneSelection& sel, const CameraConfig& config, const Bounds& area,
                SceneTiles& tiles, std::vector<Eigen::Vector3d>& street_lights) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Occupancy occ = BuildOccupancy(map, sel, area);
  const Vec2 o = tiles.origin();
  const DetailLevel detail = config.detail;
  const bool trees = detail != DetailLevel::Low, furniture = detail == DetailLevel::High;
  const bool windows = detail == DetailLevel::High;
  const double max_height = detail == DetailLevel::High ? 36 : 24;

  for (int edge_index : sel.edges) {
    const Edge& edge = map.edges[edge_index];
    if (edge.kind != EdgeKind::Normal || edge.lanes.empty()) continue;
    std::mt19937_64 rng(config.scenery_seed * 0x9E3779B97F4A7C15ULL + 12345 +
                        static_cast<std::uint64_t>(edge_index) * 0xBF58476D1CE4E5B9ULL);
    const Lane& outer = map.lanes[edge.lanes.front()];
    if (outer.shape.size() < 2 || outer.length < 10) continue;
    const bool sidewalk = outer.pedestrian && !outer.drivable;
    const Polyline boundary = OffsetPolyline(outer.shape, -0.5 * outer.width);
    const double len = PolylineLength(boundary);
    auto pose = [&](double s) { return PoseAtArcLength(boundary, s); };
    auto right_of = [](const Pose2& p) { return Vec2(std::sin(p.yaw), -std::cos(p.yaw)); };

    // Street lamps every ~30 m, on the sidewalk's outer edge (or just off the road).
    for (double s = 8 + 6 * u(rng); s < len - 5; s += 28 + 6 * u(rng)) {
      const Pose2 p = pose(s);
      const Vec2 at = p.position() + right_of(p) * (sidewalk ? -0.4 : 0.9);
      const Eigen::Vector3d bulb = AddStreetLamp(tiles.For(at, SceneLayer::kDetail), at, -right_of(p), o, 4);
      if (tiles.Keeps(at)) street_lights.push_back(bulb);
    }
    // Buildings set back behind the boundary, side by side.
    for (double s = 3 + 4 * u(rng); s < len - 6;) {
      const double frontage = 8 + 10 * u(rng), depth = 8 + 8 * u(rng), setback = 1.5 + 4 * u(rng);
      const Pose2 p = pose(std::min(len, s + 0.5 * frontage));
      OrientedBox b{p.position() + right_of(p) * (setback + 0.5 * depth), p.yaw, 0.5 * frontage, 0.5 * depth};
      const Rgb color = kFacades[rng() % std::size(kFacades)];
      const float height = static_cast<float>(5 + (max_height - 5) * std::pow(u(rng), 1.6));
      if (s + frontage < len && occ.Free(b)) {
        AddBuilding(tiles.For(b.center), b, height, color, windows, o, rng);
        OrientedBox grown = b;
        grown.half_length += 0.8;
        grown.half_width += 0.8;
        occ.FillBox(grown);
      }
      s += frontage + 1 + 4 * u(rng);
    }
    // Trees in the gaps next to the boundary.
    if (trees)
      for (double s = 4 * u(rng); s < len; s += (furniture ? 7 : 11) + 6 * u(rng)) {
        const Pose2 p = pose(s);
        const Vec2 at = p.position() + right_of(p) * (1.3 + 1.5 * u(rng));
        const OrientedBox b{at, 0, 1.0, 1.0};
        if (!occ.Free(b)) continue;
        AddTree(tiles.For(at, SceneLayer::kDetail), at, o, rng);
        occ.FillBox(b);
      }
    // Furniture: benches, bins and hydrants at the boundary.
    if (furniture)
      for (double s = 5 + 10 * u(rng); s < len - 2; s += 12 + 14 * u(rng)) {
        const Pose2 p = pose(s);
        const Vec2 at = p.position() + right_of(p) * (sidewalk ? -0.6 : 0.8);
        MeshBuilder& m = tiles.For(at, SceneLayer::kDetail);
        const float z = sidewalk ? kKerbHeight : 0.0f;
        const int kind = static_cast<int>(rng() % 3);
        if (kind == 0) {
          m.Set(kBench, semantic::kPole);
          m.Box(at, p.yaw, 0.8, 0.25, z + 0.4f, z + 0.48f, o);
          m.Box(at + right_of(p) * 0.22, p.yaw, 0.8, 0.04, z + 0.48f, z + 0.9f, o);
        } else if (kind == 1) {
          m.Set(kBin, semantic::kPole);
          m.Prism(Rel(at, o, z), 0.25f, 0.25f, 0.9f, 6);
        } else {
          m.Set(kHydrant, semantic::kPole);
          m.Prism(Rel(at, o, z), 0.15f, 0.12f, 0.7f, 6);
        }
      }
  }
}

}  // namespace sd
