// RoadMap id lookups: string id -> index tables, built once by the loader.
#include "core/road_map.hpp"

namespace sd {

namespace {
int Lookup(const std::unordered_map<std::string, int>& index, const std::string& id) {
  const auto it = index.find(id);
  return it == index.end() ? -1 : it->second;
}
}  // namespace

int RoadMap::FindEdge(const std::string& id) const { return Lookup(edge_index_, id); }
int RoadMap::FindLane(const std::string& id) const { return Lookup(lane_index_, id); }
int RoadMap::FindTrafficLight(const std::string& id) const { return Lookup(tls_index_, id); }

void RoadMap::BuildIndex() {
  edge_index_.clear();
  lane_index_.clear();
  tls_index_.clear();
  edge_index_.reserve(edges.size());
  lane_index_.reserve(lanes.size());
  tls_index_.reserve(traffic_lights.size());
  // emplace keeps the first of duplicate ids.
  for (int i = 0; i < static_cast<int>(edges.size()); ++i) edge_index_.emplace(edges[i].id, i);
  for (int i = 0; i < static_cast<int>(lanes.size()); ++i) lane_index_.emplace(lanes[i].id, i);
  for (int i = 0; i < static_cast<int>(traffic_lights.size()); ++i) {
    tls_index_.emplace(traffic_lights[i].id, i);
  }
}

int RoadMap::CountLanes(bool internal) const {
  int n = 0;
  for (const Lane& lane : lanes) n += lane.internal == internal ? 1 : 0;
  return n;
}

}  // namespace sd
