#include "core/route_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/config_error.hpp"

namespace sd {
namespace {

struct Piece {
  Polyline line;
  int lane;
};

// The connection of `from_lane` whose target lane lies on `to_edge`, -1 if none.
const Connection* FindLink(const RoadMap& map, int from_lane, int to_lane) {
  for (const Connection& c : map.lanes[from_lane].out)
    if (c.to_lane == to_lane) return &c;
  return nullptr;
}

// Blends from lane a to lane b along one edge (a lane change in the middle of the edge).
Polyline BlendLanes(const Polyline& a, const Polyline& b, double spacing) {
  Polyline ra = ResamplePolyline(a, spacing);
  const double la = PolylineLength(a), lb = PolylineLength(b);
  Polyline out;
  out.reserve(ra.size());
  std::vector<double> sa = CumulativeLength(ra);
  for (std::size_t i = 0; i < ra.size(); ++i) {
    const double u = la > 0 ? sa[i] / la : 0;
    const Vec2 pb = PoseAtArcLength(b, u * lb).position();
    double w = std::clamp((u - 0.25) / 0.5, 0.0, 1.0);
    w = w * w * (3 - 2 * w);  // smoothstep
    out.push_back(ra[i] * (1 - w) + pb * w);
  }
  return out;
}

void Append(std::vector<Piece>& pieces, Polyline line, int lane) {
  if (line.size() >= 2) pieces.push_back({std::move(line), lane});
}

}  // namespace

Route BuildRoute(const RoadMap& map, const std::vector<std::string>& edge_ids, const std::string& name,
                 const RouteBuildOptions& opt, const std::string& source) {
  Route route;
  route.name = name;
  route.edges = edge_ids;
  const std::string where = source.empty() ? map.source_file : source;
  if (edge_ids.empty()) throw ConfigError(where, "route " + name, "route has no edges");
  for (const std::string& id : edge_ids) {
    const int e = map.FindEdge(id);
    if (e < 0)
      throw ConfigError(where, "route " + name, "edge '" + id + "' is not in the network " + map.source_file,
                        "check the route's edge ids against the .net.xml");
    route.edge_indices.push_back(e);
  }
  const std::size_t n = route.edge_indices.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (route.edge_indices[i] == route.edge_indices[j])
        throw ConfigError(where, "route " + name, "edge '" + edge_ids[i] + "' appears twice",
                          "split the route so that no edge is driven twice");

  // Drivable lanes per edge.
  std::vector<std::vector<int>> lanes(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int l : map.edges[route.edge_indices[i]].lanes)
      if (map.lanes[l].drivable) lanes[i].push_back(l);
    if (lanes[i].empty())
      throw ConfigError(where, "route " + name, "edge '" + edge_ids[i] + "' has no lane for cars",
                        "routes may use only edges that allow passenger cars");
  }
  // Dynamic programme over (edge, entry lane) -> (exit lane): cost = lane changes.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> entry_cost(n), exit_cost(n);
  std::vector<std::vector<int>> exit_from(n), entry_from(n);
  for (std::size_t i = 0; i < n; ++i) {
    entry_cost[i].assign(lanes[i].size(), kInf);
    exit_cost[i].assign(lanes[i].size(), kInf);
    exit_from[i].assign(lanes[i].size(), -1);
    entry_from[i].assign(lanes[i].size(), -1);
  }
  for (std::size_t a = 0; a < lanes[0].size(); ++a) entry_cost[0][a] = 0.01 * a;  // prefer right
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t b = 0; b < lanes[i].size(); ++b)
      for (std::size_t a = 0; a < lanes[i].size(); ++a) {
        const double c = entry_cost[i][a] + std::abs(static_cast<double>(a) - static_cast<double>(b));
        if (c < exit_cost[i][b]) {
          exit_cost[i][b] = c;
          exit_from[i][b] = static_cast<int>(a);
        }
      }
    if (i + 1 == n) break;
    bool any = false;
    for (std::size_t b = 0; b < lanes[i].size(); ++b) {
      if (exit_cost[i][b] == kInf) continue;
      for (std::size_t c = 0; c < lanes[i + 1].size(); ++c)
        if (FindLink(map, lanes[i][b], lanes[i + 1][c]) && exit_cost[i][b] < entry_cost[i + 1][c]) {
          entry_cost[i + 1][c] = exit_cost[i][b];
          entry_from[i + 1][c] = static_cast<int>(b);
          any = true;
        }
    }
    if (!any)
      throw ConfigError(where, "route " + name,
                        "edges '" + edge_ids[i] + "' and '" + edge_ids[i + 1] + "' do not connect",
                        "consecutive route edges must be joined by a junction connection for cars");
  }
  // Backtrack.
  std::vector<int> entry(n), exit(n);
  {
    int b =
        static_cast<int>(std::min_element(exit_cost[n - 1].begin(), exit_cost[n - 1].end()) - exit_cost[n - 1].begin());
    for (std::size_t k = n; k-- > 0;) {
      exit[k] = b;
      entry[k] = exit_from[k][b];
      if (k > 0) b = entry_from[k][entry[k]];
    }
  }

  // Geometry pieces: lane (with blended lane change), then the junction's internal lanes.
  std::vector<Piece> pieces;
  std::vector<std::pair<std::size_t, const Connection*>> links;  // piece index after which a link starts
  for (std::size_t i = 0; i < n; ++i) {
    const Lane& la = map.lanes[lanes[i][entry[i]]];
    const Lane& lb = map.lanes[lanes[i][exit[i]]];
    if (entry[i] == exit[i] || la.length < opt.lane_change_min)
      Append(pieces, (entry[i] == exit[i] ? la : lb).shape, lanes[i][exit[i]]);
    else
      Append(pieces, BlendLanes(la.shape, lb.shape, opt.waypoint_spacing), lanes[i][exit[i]]);
    if (i + 1 == n) break;
    const int from = lanes[i][exit[i]], to = lanes[i + 1][entry[i + 1]];
    const Connection* link = FindLink(map, from, to);
    links.emplace_back(pieces.size(), link);
    int via = link->via_lane;
    for (int guard = 0; via >= 0 && guard < 8; ++guard) {
      Append(pieces, map.lanes[via].shape, via);
      int next = -1;
      for (const Connection& c : map.lanes[via].out)
        if (c.to_lane == to) next = c.via_lane;
      via = next;
    }
  }

  // Concatenate, dropping duplicate joints, then resample to dense waypoints.
  Polyline all;
  std::vector<int> seg_lane;  // lane of segment k (all[k] -> all[k+1])
  std::vector<double> piece_end_s;
  for (const Piece& p : pieces) {
    for (std::size_t k = 0; k < p.line.size(); ++k) {
      if (!all.empty() && (p.line[k] - all.back()).norm() < 1e-3) continue;
      if (!all.empty()) seg_lane.push_back(p.lane);
      all.push_back(p.line[k]);
    }
    piece_end_s.push_back(PolylineLength(all));
  }
  if (all.size() < 2) throw ConfigError(where, "route " + name, "route geometry is empty");
  const std::vector<double> cum = CumulativeLength(all);
  route.length = cum.back();
  // Every `spacing` metres, plus the route's exact end when the last step falls short of it.
  int count = std::max(2, static_cast<int>(std::floor(route.length / opt.waypoint_spacing)) + 1);
  if (route.length - (count - 1) * opt.waypoint_spacing > 0.05 * opt.waypoint_spacing) ++count;
  std::size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = std::min(route.length, k * opt.waypoint_spacing);
    while (seg + 2 < all.size() && cum[seg + 1] < s) ++seg;
    RouteWaypoint w;
    const Pose2 pose = PoseAtArcLength(all, s);
    w.position = pose.position();
    w.yaw = pose.yaw;
    w.s = s;
    w.lane = seg_lane[std::min(seg, seg_lane.size() - 1)];
    w.speed_limit = map.lanes[w.lane].speed_limit;
    route.waypoints.push_back(w);
  }

  // Stop lines the route crosses (signals and stop signs) at the end of the lane piece.
  for (const auto& [piece_idx, link] : links)
    if (link->stop_line >= 0) route.stops.push_back({link->stop_line, piece_end_s[piece_idx - 1]});

  // GNSS targets: at every turn (entry and exit of the junction) and every target_spacing m.
  std::vector<GnssTarget> targets;
  auto add_target = [&](double s, RouteCommand cmd) {
    const Pose2 p = PoseAtArcLength(all, std::clamp(s, 0.0, route.length));
    GnssTarget t;
    t.position = p.position();
    t.s = std::clamp(s, 0.0, route.length);
    t.command = cmd;
    if (map.geo.valid()) t.geo = map.geo.ToGeo(t.position);
    targets.push_back(t);
  };
  add_target(0, RouteCommand::LaneFollow);
  for (std::size_t k = 0; k < links.size(); ++k) {
    const Connection* link = links[k].second;
    const std::size_t before = links[k].first;  // pieces [0, before) precede the junction
    const double s_in = piece_end_s[before - 1];
    // The junction ends where the next non-internal piece starts.
    std::size_t after = before;
    while (after < pieces.size() && map.lanes[pieces[after].lane].internal) ++after;
    const double s_out = after > 0 ? piece_end_s[after - 1] : s_in;
    const bool turn = link->dir == TurnDir::Left || link->dir == TurnDir::Right || link->dir == TurnDir::PartLeft ||
                      link->dir == TurnDir::PartRight || link->dir == TurnDir::UTurn;
    if (turn) {
      const RouteCommand cmd =
          (link->dir == TurnDir::Right || link->dir == TurnDir::PartRight) ? RouteCommand::Right : RouteCommand::Left;
      add_target(s_in, cmd);
      add_target(s_out, RouteCommand::LaneFollow);
    } else if (map.lanes[link->to_lane].edge >= 0 && link->via_lane >= 0) {
      add_target(s_in, RouteCommand::Straight);
    }
  }
  add_target(route.length, RouteCommand::LaneFollow);
  std::sort(targets.begin(), targets.end(), [](const GnssTarget& a, const GnssTarget& b) { return a.s < b.s; });
  // Fill gaps longer than the spacing, drop near-duplicates.
  for (const GnssTarget& t : targets) {
    if (!route.targets.empty()) {
      const double gap = t.s - route.targets.back().s;
      if (gap < 1.0) continue;
      const int extra = static_cast<int>(std::ceil(gap / opt.target_spacing)) - 1;
      const double s0 = route.targets.back().s;
      for (int j = 1; j <= extra; ++j) {
        const double s = s0 + gap * j / (extra + 1);
        const Pose2 p = PoseAtArcLength(all, s);
        GnssTarget f;
        f.position = p.position();
        f.s = s;
        if (map.geo.valid()) f.geo = map.geo.ToGeo(f.position);
        route.targets.push_back(f);
      }
    }
    route.targets.push_back(t);
  }
  return route;
}

}  // namespace sd
