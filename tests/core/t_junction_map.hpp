// A tiny hand-built T junction shared by the core tests: lane A runs east 0..95 m into the
// signalised junction J1 (polygon 95..105 x -5..5); internal lanes lead straight to B (east),
// left to C (north) and right to E (south); Ar is A's opposite lane; D is joined to nothing.
// One stop line per link; `straight` makes the straight link a stop sign instead of a signal.
#pragma once

#include <cmath>
#include <string>

#include "core/road_map.hpp"

namespace sd::test {

inline Polyline Arc(Vec2 centre, double r, double a0, double a1, int n = 9) {
  Polyline p;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    p.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
  }
  return p;
}

struct TMap {
  RoadMap map;
  int a = -1, ar = -1, b = -1, c = -1, e = -1, d = -1;   // lanes
  int via_straight = -1, via_left = -1, via_right = -1;  // internal lanes
  int stop_straight = -1, stop_left = -1, stop_right = -1;
};

inline int AddEdge(RoadMap& m, const std::string& id, EdgeKind kind, int from, int to, Polyline shape,
                   double speed = 13.89) {
  Edge e;
  e.id = id;
  e.kind = kind;
  e.from_junction = from;
  e.to_junction = to;
  Lane l;
  l.id = id + "_0";
  l.edge = static_cast<int>(m.edges.size());
  l.shape = std::move(shape);
  l.length = PolylineLength(l.shape);
  l.speed_limit = speed;
  l.drivable = true;
  l.internal = kind == EdgeKind::Internal;
  e.lanes.push_back(static_cast<int>(m.lanes.size()));
  e.length = l.length;
  m.lanes.push_back(std::move(l));
  m.edges.push_back(std::move(e));
  return m.edges.back().lanes.front();
}

inline int AddStopLine(RoadMap& m, int from, int to, int via, LinkControl control, int link) {
  StopLine sl;
  sl.from_lane = from;
  sl.to_lane = to;
  sl.via_lane = via;
  sl.control = control;
  if (control == LinkControl::Signal) {
    sl.tls = 0;
    sl.link_index = link;
  }
  const Lane& lane = m.lanes[from];
  const Vec2 end = lane.shape.back(), dir = (end - lane.shape[lane.shape.size() - 2]).normalized();
  const Vec2 left(-dir.y(), dir.x());
  sl.left = end + left * (0.5 * lane.width);
  sl.right = end - left * (0.5 * lane.width);
  sl.heading = std::atan2(dir.y(), dir.x());
  m.stop_lines.push_back(sl);
  return static_cast<int>(m.stop_lines.size()) - 1;
}

inline void Link(RoadMap& m, int from, int to, int via, TurnDir dir, LinkControl control, int stop) {
  Connection c;
  c.to_lane = to;
  c.via_lane = via;
  c.control = control;
  c.dir = dir;
  c.stop_line = stop;
  m.lanes[from].out.push_back(c);
  if (via >= 0) {
    Connection vc;
    vc.to_lane = to;
    vc.control = control;
    vc.dir = dir;
    m.lanes[via].out.push_back(vc);
  }
}

inline TMap MakeTMap(LinkControl straight = LinkControl::Signal) {
  TMap t;
  RoadMap& m = t.map;
  m.source_file = "inline_t.net.xml";
  m.junctions = {{"J0", JunctionType::DeadEnd, {0, 0}, {}},
                 {"J1", JunctionType::TrafficLight, {100, 0}, {{95, -5}, {105, -5}, {105, 5}, {95, 5}}},
                 {"J2", JunctionType::DeadEnd, {200, 0}, {}},
                 {"J3", JunctionType::DeadEnd, {100, 105}, {}},
                 {"J4", JunctionType::DeadEnd, {100, -105}, {}}};
  t.a = AddEdge(m, "A", EdgeKind::Normal, 0, 1, {{0, 0}, {50, 0}, {95, 0}});
  t.ar = AddEdge(m, "Ar", EdgeKind::Normal, 1, 0, {{95, 3.2}, {0, 3.2}});
  t.via_straight = AddEdge(m, ":J1_0", EdgeKind::Internal, -1, -1, {{95, 0}, {105, 0}}, 8.0);
  t.via_left = AddEdge(m, ":J1_1", EdgeKind::Internal, -1, -1, Arc({95, 5}, 5, -kPi / 2, 0), 6.0);
  t.via_right = AddEdge(m, ":J1_2", EdgeKind::Internal, -1, -1, Arc({95, -5}, 5, kPi / 2, 0), 5.0);
  t.b = AddEdge(m, "B", EdgeKind::Normal, 1, 2, {{105, 0}, {200, 0}});
  t.c = AddEdge(m, "C", EdgeKind::Normal, 1, 3, {{100, 5}, {100, 105}});
  t.e = AddEdge(m, "E", EdgeKind::Normal, 1, 4, {{100, -5}, {100, -105}});
  t.d = AddEdge(m, "D", EdgeKind::Normal, 2, 3, {{210, 10}, {210, 100}});  // joined to nothing
  m.edges[0].opposite = 1;
  m.edges[1].opposite = 0;
  TrafficLight tl;
  tl.id = "J1";
  tl.phases.push_back({30, 30, 30, "GGG"});
  tl.num_links = 3;
  m.traffic_lights.push_back(tl);
  t.stop_straight = AddStopLine(m, t.a, t.b, t.via_straight, straight, 0);
  t.stop_left = AddStopLine(m, t.a, t.c, t.via_left, LinkControl::Signal, 1);
  t.stop_right = AddStopLine(m, t.a, t.e, t.via_right, LinkControl::Signal, 2);
  Link(m, t.a, t.b, t.via_straight, TurnDir::Straight, straight, t.stop_straight);
  Link(m, t.a, t.c, t.via_left, TurnDir::Left, LinkControl::Signal, t.stop_left);
  Link(m, t.a, t.e, t.via_right, TurnDir::Right, LinkControl::Signal, t.stop_right);
  m.bounds = Bounds::Of(m.lanes.front().shape);
  for (const Lane& l : m.lanes)
    for (const Vec2& p : l.shape) m.bounds.Extend(p);
  m.BuildIndex();
  return t;
}

}  // namespace sd::test
