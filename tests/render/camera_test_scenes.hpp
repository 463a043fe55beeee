// Tiny scenes for the camera tests: a straight two-lane road along +x with edges, sidewalks
// and a signalised stop line at x = 20 on the eastbound lane, bounds filled in.
#pragma once

#include "render/camera/camera_config.hpp"
#include "tests/render/bev_test_scenes.hpp"

namespace sd::test {

inline RoadMap SignalRoad() {
  RoadMap map = StraightRoad(-100, 20);
  AddLane(map, {Vec2(-100, -4.2), Vec2(20, -4.2)}, 2.0, false);  // eastbound sidewalk
  map.lanes[2].pedestrian = true;
  Edge east, west;
  east.id = "east";
  east.lanes = {2, 0};
  west.id = "west";
  west.lanes = {1};
  map.edges = {east, west};
  map.lanes[2].edge = 0;
  map.lanes[2].index_in_edge = 0;
  map.lanes[0].edge = 0;
  map.lanes[0].index_in_edge = 1;
  map.lanes[1].edge = 1;
  const int sl = AddStopLine(map, 0, LinkControl::Signal);
  map.stop_lines[sl].tls = 0;
  map.bounds = Bounds::Of({Vec2(-100, -6), Vec2(20, 4)});
  map.BuildIndex();
  return map;
}

// The ego on the eastbound lane, `back` metres before the stop line (x = 20).
inline WorldState EgoBefore(const RoadMap& map, double back) {
  WorldState w;
  w.ego.pose = Pose2{20 - back, -1.6, 0};
  w.stop_lines.assign(map.stop_lines.size(), SignalState::Green);
  return w;
}

}  // namespace sd::test
