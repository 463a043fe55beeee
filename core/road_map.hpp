// RoadMap: the compiled, read-only road network of one town (MuJoCo's "model" side).
// Built once at load by sumo_bridge from a .net.xml; the hot loop sees integer indices only.
// Everything is in the map frame (x east, y north, metres); lane shapes run in the
// direction of travel. SUMO string ids are kept for messages and for the bridge.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/geo_reference.hpp"
#include "core/geometry.hpp"

namespace sd {

enum class EdgeKind : std::uint8_t { Normal, Internal, Crossing, WalkingArea };

// How a link (connection) is controlled.
enum class LinkControl : std::uint8_t {
  Priority,    // major road, no sign (SUMO 'M')
  Yield,       // minor road / must yield (SUMO 'm', '=')
  Stop,        // stop sign (SUMO 's', priority_stop)
  AllWayStop,  // all-way stop (SUMO 'w')
  Signal,      // traffic light
  Uncontrolled
};

// Turn direction of a link (SUMO's dir: s, l, r, t, L, R).
enum class TurnDir : std::uint8_t { Straight, Left, Right, UTurn, PartLeft, PartRight, Invalid };

struct Connection {
  int to_lane = -1;    // lane index the link leads to (a normal or internal lane)
  int via_lane = -1;   // first internal lane of the link inside the junction, -1 if none
  int stop_line = -1;  // index into RoadMap::stop_lines when signal- or sign-controlled, else -1
  LinkControl control = LinkControl::Uncontrolled;
  TurnDir dir = TurnDir::Straight;
};

struct Lane {
  std::string id;               // SUMO lane id
  int edge = -1;                // owning edge index
  int index_in_edge = 0;        // 0 = rightmost
  Polyline shape;               // centreline in driving direction, m, map frame
  double width = 3.2;           // m
  double length = 0;            // m (along the shape)
  double speed_limit = 13.89;   // m/s
  bool drivable = false;        // passenger cars allowed
  bool pedestrian = false;      // pedestrians allowed (sidewalk, crossing, walking area)
  bool internal = false;        // inside a junction
  int left = -1, right = -1;    // neighbour lanes of the same edge (-1 none)
  std::vector<Connection> out;  // outgoing links
};

struct Edge {
  std::string id;
  EdgeKind kind = EdgeKind::Normal;
  int from_junction = -1, to_junction = -1;
  std::vector<int> lanes;  // lane indices, rightmost first
  int opposite = -1;       // edge running the other way between the same junctions, -1 if none
  double length = 0;       // m (lane 0)
};

enum class JunctionType : std::uint8_t {
  TrafficLight,
  Priority,
  PriorityStop,
  AllWayStop,
  RightBeforeLeft,
  DeadEnd,
  Internal,
  Other
};

struct Junction {
  std::string id;
  JunctionType type = JunctionType::Other;
  Vec2 center{0, 0};
  Polyline polygon;  // may be empty
};

// A stop line: where the lane `from_lane` meets the junction, for one signalised or
// stop-sign link. `left`/`right` are the ends of the line across the lane (m, map frame).
struct StopLine {
  int from_lane = -1, to_lane = -1, via_lane = -1;
  LinkControl control = LinkControl::Signal;  // Signal, Stop or AllWayStop
  int tls = -1;                               // index into RoadMap::traffic_lights for signals, else -1
  int link_index = -1;                        // SUMO link index within the light's state string
  Vec2 left{0, 0}, right{0, 0};
  Vec2 center() const { return (left + right) * 0.5; }
  double heading = 0;  // rad, direction of travel over the line
};

enum class MarkingType : std::uint8_t { Solid, Broken };
enum class MarkingColor : std::uint8_t { White, Yellow };

// A painted line along a road (never inside junctions).
struct LaneMarking {
  Polyline line;
  MarkingType type = MarkingType::Solid;
  MarkingColor color = MarkingColor::White;
};

struct SignalPhase {
  double duration = 0, min_duration = 0, max_duration = 0;  // s
  std::string state;                                        // SUMO's per-link characters (rRyYgGsuo...)
};

// A traffic-light programme as written in the net (tlLogic).
struct TrafficLight {
  std::string id;          // SUMO tls id
  std::string program_id;  // programme id in the net
  std::string type;        // "static", "actuated", ...
  double offset = 0;       // s
  std::vector<SignalPhase> phases;
  int num_links = 0;  // length of the state strings
};

// A pedestrian crossing over a road (SUMO crossing edge).
struct Crossing {
  int edge = -1;
  Polyline shape;  // centreline, m
  double width = 4;
};

struct RoadMap {
  std::string source_file;  // path of the .net.xml
  std::vector<Edge> edges;
  std::vector<Lane> lanes;
  std::vector<Junction> junctions;
  std::vector<StopLine> stop_lines;
  std::vector<TrafficLight> traffic_lights;
  std::vector<Crossing> crossings;
  std::vector<LaneMarking> markings;
  Bounds bounds;     // of all lane shapes
  GeoReference geo;  // from the net's <location>

  // Id lookups (for loading routes and configs; not for the hot loop). -1 when absent.
  int FindEdge(const std::string& id) const;
  int FindLane(const std::string& id) const;
  int FindTrafficLight(const std::string& id) const;
  // Fills the id lookup tables; called by the loader after filling the vectors.
  void BuildIndex();

  int CountLanes(bool internal) const;

 private:
  std::unordered_map<std::string, int> edge_index_, lane_index_, tls_index_;
};

}  // namespace sd
