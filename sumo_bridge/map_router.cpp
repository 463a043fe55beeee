#include "sumo_bridge/map_router.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace sd {
namespace {

// The normal lane a link from a normal lane ends on (through the junction's internal lanes), -1 none.
int NormalLaneAfter(const RoadMap& map, const Connection& c) {
  int lane = c.to_lane;
  for (int hops = 0; lane >= 0 && map.lanes[lane].internal && hops < 16; ++hops)
    lane = map.lanes[lane].out.empty() ? -1 : map.lanes[lane].out.front().to_lane;
  return lane >= 0 && !map.lanes[lane].internal ? lane : -1;
}

}  // namespace

MapRouter::MapRouter(const RoadMap& map) : map_(map), next_(map.edges.size()), seconds_(map.edges.size(), -1.0) {
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    const Edge& edge = map.edges[e];
    if (edge.kind != EdgeKind::Normal) continue;
    double fastest = 0;
    for (int l : edge.lanes)
      if (map.lanes[l].drivable) fastest = std::max(fastest, map.lanes[l].speed_limit);
    if (fastest <= 0) continue;
    seconds_[e] = edge.length / fastest;
    for (int l : edge.lanes) {
      if (!map.lanes[l].drivable) continue;
      for (const Connection& c : map.lanes[l].out) {
        const int to = NormalLaneAfter(map, c);
        if (to >= 0 && map.lanes[to].drivable) next_[e].push_back(map.lanes[to].edge);
      }
    }
    std::sort(next_[e].begin(), next_[e].end());
    next_[e].erase(std::unique(next_[e].begin(), next_[e].end()), next_[e].end());
  }
}

std::vector<std::string> MapRouter::Route(const std::string& from, const std::string& to) const {
  const int a = map_.FindEdge(from), b = map_.FindEdge(to);
  if (a < 0 || b < 0 || seconds_[a] < 0 || seconds_[b] < 0) return {};
  if (a == b) return {from};
  std::vector<double> best(map_.edges.size(), std::numeric_limits<double>::infinity());
  std::vector<int> prev(map_.edges.size(), -1);
  using Item = std::pair<double, int>;  // s to the end of the edge, edge
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  best[a] = seconds_[a];
  open.push({best[a], a});
  while (!open.empty()) {
    const auto [s, e] = open.top();
    open.pop();
    if (s > best[e]) continue;
    if (e == b) break;
    for (int n : next_[e]) {
      const double t = s + seconds_[n];
      if (t < best[n]) best[n] = t, prev[n] = e, open.push({t, n});
    }
  }
  if (prev[b] < 0) return {};
  std::vector<std::string> ids;
  for (int e = b; e >= 0; e = e == a ? -1 : prev[e]) ids.push_back(map_.edges[e].id);
  std::reverse(ids.begin(), ids.end());
  return ids;
}

}  // namespace sd
