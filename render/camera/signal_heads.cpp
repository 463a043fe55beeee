#include "render/camera/signal_heads.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace sd {
namespace {

constexpr Rgb kPole{70, 72, 74}, kHousing{28, 30, 30};
constexpr Rgb kRedLens{200, 30, 20}, kYellowLens{220, 170, 20}, kGreenLens{30, 200, 90};

Eigen::Vector3f Rel(const Eigen::Vector3d& p, const Vec2& o) {
  return {static_cast<float>(p.x() - o.x()), static_cast<float>(p.y() - o.y()), static_cast<float>(p.z())};
}

// Housing plus three lamps facing `facing` (rad) with the lamp face centred at `c` (map frame).
SignalHead AddHead(MeshBuilder& m, const Vec2& o, const Eigen::Vector3d& c, double facing, int stop_line) {
  const Eigen::Vector3d f(std::cos(facing), std::sin(facing), 0), l(-std::sin(facing), std::cos(facing), 0);
  const Eigen::Vector3d up(0, 0, 1);
  const double hw = 0.2, hh = 0.55, depth = 0.3;
  // Housing: a box behind the face.
  m.Set(kHousing, semantic::kTrafficLight);
  const Eigen::Vector3d back = c - f * depth;
  auto corner = [&](const Eigen::Vector3d& base, double s, double t) { return Rel(base + l * s + up * t, o); };
  // front face (towards f), back, sides, top, bottom
  m.Quad(corner(c, -hw, -hh), corner(c, hw, -hh), corner(c, hw, hh), corner(c, -hw, hh));
  m.Quad(corner(back, hw, -hh), corner(back, -hw, -hh), corner(back, -hw, hh), corner(back, hw, hh));
  m.Quad(corner(back, -hw, -hh), corner(c, -hw, -hh), corner(c, -hw, hh), corner(back, -hw, hh));
  m.Quad(corner(c, hw, -hh), corner(back, hw, -hh), corner(back, hw, hh), corner(c, hw, hh));
  m.Quad(corner(c, -hw, hh), corner(c, hw, hh), corner(back, hw, hh), corner(back, -hw, hh));
  m.Quad(corner(back, -hw, -hh), corner(back, hw, -hh), corner(c, hw, -hh), corner(c, -hw, -hh));
  SignalHead head;
  head.stop_line = stop_line;
  head.facing = facing;
  const double r = 0.14;
  const std::uint8_t mats[3] = {material::kLampRed, material::kLampYellow, material::kLampGreen};
  const Rgb lens[3] = {kRedLens, kYellowLens, kGreenLens};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d lc = c + f * 0.02 + up * (0.35 * (1 - k));
    m.Set(lens[k], semantic::kTrafficLight, mats[k], static_cast<std::uint16_t>(stop_line));
    m.Quad(corner(lc, -r, -r), corner(lc, r, -r), corner(lc, r, r), corner(lc, -r, r));
    (k == 0 ? head.red : k == 1 ? head.yellow : head.green) = lc;
  }
  return head;
}

void AddPole(MeshBuilder& m, const Vec2& o, const Vec2& base, float height, int sides) {
  m.Set(kPole, semantic::kPole);
  m.Prism(Eigen::Vector3f(static_cast<float>(base.x() - o.x()), static_cast<float>(base.y() - o.y()), 0.0f), 0.1f,
          0.08f, height, sides, false);
}

// Metres the junction reaches past the stop line along its heading.
double JunctionDepth(const RoadMap& map, const StopLine& sl, int junction) {
  const Vec2 f(std::cos(sl.heading), std::sin(sl.heading));
  double depth = 12.0;
  if (junction >= 0 && map.junctions[junction].polygon.size() >= 3) {
    depth = 0;
    for (const Vec2& p : map.junctions[junction].polygon) depth = std::max(depth, (p - sl.center()).dot(f));
  }
  return std::clamp(depth, 4.0, 60.0);
}

}  // namespace

void AddSignalHeads(const RoadMap& map, const SceneSelection& sel, const CameraConfig& config, SceneTiles& tiles,
                    std::vector<SignalHead>& heads) {
  const Vec2 o = tiles.origin();
  const int sides = config.detail == DetailLevel::Low ? 4 : 6;
  // Per approach edge: per lane the stop line whose state the lane's head shows (straight
  // link if the lane has one, else its first signalised link).
  std::map<int, std::map<int, int>> approach;  // edge -> (index_in_edge -> stop line)
  for (int k : sel.stop_lines) {
    const StopLine& sl = map.stop_lines[k];
    if (sl.control != LinkControl::Signal || sl.from_lane < 0) continue;
    const Lane& lane = map.lanes[sl.from_lane];
    if (lane.edge < 0) continue;
    auto& lanes = approach[lane.edge];
    auto it = lanes.find(lane.index_in_edge);
    bool straight = false;
    for (const Connection& c : lane.out)
      if (c.stop_line == k && c.dir == TurnDir::Straight) straight = true;
    if (it == lanes.end() || straight) lanes[lane.index_in_edge] = k;
  }
  for (const auto& [edge, lanes] : approach) {
    const StopLine& right_sl = map.stop_lines[lanes.begin()->second];
    const StopLine& left_sl = map.stop_lines[lanes.rbegin()->second];
    const double heading = right_sl.heading;
    const Vec2 f(std::cos(heading), std::sin(heading)), r(std::sin(heading), -std::cos(heading));
    const double facing = heading + kPi;
    Vec2 shift(0, 0);  // from the near-side placement to the actual one
    if (config.lights == LightPlacement::FarSide)
      shift = f * (JunctionDepth(map, right_sl, map.edges[edge].to_junction) + 1.5);
    const Vec2 pole = right_sl.right + r * 1.2 - f * 0.6 + shift;
    if (!tiles.Keeps(pole)) continue;
    MeshBuilder& m = tiles.For(pole, SceneLayer::kDetail);
    const float height = 6.0f;
    AddPole(m, o, pole, height, sides);
    // Mast arm from the pole to over the leftmost lane.
    const Vec2 arm_end = left_sl.center() - f * 0.6 + shift;
    m.Set(kPole, semantic::kPole);
    const Vec2 arm_mid = 0.5 * (pole + arm_end);
    const double arm_len = (arm_end - pole).norm();
    const double arm_yaw = std::atan2(arm_end.y() - pole.y(), arm_end.x() - pole.x());
    m.Box(arm_mid, arm_yaw, 0.5 * arm_len + 0.1, 0.07, height - 0.45f, height - 0.3f, o);
    // A head over every lane, hanging from the arm, and one low on the pole.
    for (const auto& [index, sl_index] : lanes) {
      const StopLine& sl = map.stop_lines[sl_index];
      const Vec2 c = sl.center() - f * 0.6 + shift;
      heads.push_back(AddHead(m, o, Eigen::Vector3d(c.x(), c.y(), height - 1.1), facing, sl_index));
    }
    const Vec2 low = pole - r * 0.05 + f * 0.0;
    heads.push_back(AddHead(m, o, Eigen::Vector3d(low.x(), low.y(), 2.9) - Eigen::Vector3d(f.x(), f.y(), 0) * 0.15,
                            facing, lanes.begin()->second));
  }
}

}  // namespace sd
