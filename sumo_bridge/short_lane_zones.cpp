#include "sumo_bridge/short_lane_zones.hpp"

#include <algorithm>

namespace sd {
namespace {

constexpr double kBefore = 2.0;  // m the zone opens before the short lane (front bumper)
constexpr double kAfter = 1.0;   // m it stays open after the back has left the lane

// `to` follows `from` directly: a link to or via it, or a neighbour of the same edge (a
// blended lane change).
bool Linked(const RoadMap& map, int from, int to) {
  const Lane& a = map.lanes[from];
  if (a.edge == map.lanes[to].edge) return true;
  for (const Connection& c : a.out)
    if (c.to_lane == to || c.via_lane == to) return true;
  return false;
}

}  // namespace

std::vector<ArcInterval> ShortLaneZones(const RoadMap& map, const Route& route, double ego_length) {
  std::vector<ArcInterval> zones;
  const auto& wps = route.waypoints;
  auto add = [&](double begin, double end) { zones.push_back({begin - kBefore, end + ego_length + kAfter}); };
  for (std::size_t k = 0; k < wps.size(); ++k) {
    const int lane = wps[k].lane;
    if (lane < 0) continue;
    if (map.lanes[lane].length < kShortLaneLength) add(wps[k].s, wps[k].s + map.lanes[lane].length);
    if (k == 0 || wps[k - 1].lane < 0 || wps[k - 1].lane == lane) continue;
    if (!Linked(map, wps[k - 1].lane, lane)) add(wps[k - 1].s, wps[k].s);  // a lane between them
  }
  std::sort(zones.begin(), zones.end(), [](const ArcInterval& a, const ArcInterval& b) { return a.begin < b.begin; });
  return zones;
}

bool InShortLaneZone(const std::vector<ArcInterval>& zones, double front_s) {
  for (const ArcInterval& z : zones) {
    if (z.begin > front_s) return false;  // sorted by begin
    if (z.Contains(front_s)) return true;
  }
  return false;
}

}  // namespace sd
