// RouteCheck: whether the ego can drive an edge sequence of a RoadMap as the geometry is,
// before the route is built or given to SUMO. A route fails when an edge has no lane for
// passenger cars, two consecutive edges have no car link (or only links through internal
// lanes cars may not use), the only links are turnarounds the ego cannot make (SUMO's
// dir 't'; allowed only with `allow_turnarounds` and a turning circle that fits), or an
// edge is too short for the lane changes that lead to a lane linked to the next edge
// (`lane_change_length` m per change; the first edge's lane is free). All lengths in m.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/road_map.hpp"

namespace sd {

struct RouteCheckOptions {
  bool allow_turnarounds = false;    // turnaround links allowed where min_turn_radius fits
  double min_turn_radius = 3.9;      // m, the ego's smallest turn (wheelbase / tan(max steer))
  double lane_change_length = 20.0;  // m of edge the ego needs for one lane change
};

enum class RouteDefectKind { UnknownEdge, NoCarLane, NotConnected, Turnaround, LaneChange };

// Why a route cannot be driven: the kind, where (an edge id, or a link "from_lane -> to_lane"),
// the problem in words and how to fix it.
struct RouteDefect {
  RouteDefectKind kind = RouteDefectKind::NotConnected;
  std::string where;
  std::string problem;
  std::string hint;
};

// Routes a planner checked and turned down (random routes are skipped, not refused): counts
// by defect kind (RouteDefectName) and the first few defects as "where: problem".
struct RouteCheckTally {
  int checked = 0;
  std::map<std::string, int> skipped;
  std::vector<std::string> examples;
  int total() const;
  void Add(const RouteDefect& defect);
};

// A short name of the kind for counts and messages ("turnaround", "lane_change", ...).
const char* RouteDefectName(RouteDefectKind kind);

// The ego's smallest turning radius (m) for a wheelbase (m) and front-wheel steering limit (rad).
double MinTurnRadius(double wheelbase, double max_steer);

// std::nullopt when the ego can drive `edge_ids` in order, else the first defect found.
std::optional<RouteDefect> CheckRoute(const RoadMap& map, const std::vector<std::string>& edge_ids,
                                      const RouteCheckOptions& options = {});

}  // namespace sd
