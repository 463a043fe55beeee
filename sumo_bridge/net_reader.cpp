#include "sumo_bridge/net_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <pugixml.hpp>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/config_error.hpp"

namespace sd {
namespace {

Polyline ParseShape(const char* s) {
  Polyline pts;
  std::istringstream in(s);
  std::string tok;
  while (in >> tok) {
    auto comma = tok.find(',');
    if (comma == std::string::npos) continue;
    pts.emplace_back(std::stod(tok.substr(0, comma)), std::stod(tok.substr(comma + 1)));
  }
  return pts;
}

std::vector<std::string> Tokens(const char* s) {
  std::vector<std::string> out;
  std::istringstream in(s ? s : "");
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

bool Has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// SUMO permission semantics: `allow` lists the classes allowed; otherwise everything but
// `disallow` is allowed ("all" means every class).
bool Allows(const pugi::xml_node& lane, const std::string& vclass) {
  auto allow = Tokens(lane.attribute("allow").as_string());
  if (!allow.empty()) return Has(allow, vclass) || Has(allow, "all");
  auto disallow = Tokens(lane.attribute("disallow").as_string());
  return !(Has(disallow, vclass) || Has(disallow, "all"));
}

EdgeKind ParseEdgeKind(const std::string& fn) {
  return fn == "internal"      ? EdgeKind::Internal
         : fn == "crossing"    ? EdgeKind::Crossing
         : fn == "walkingarea" ? EdgeKind::WalkingArea
                               : EdgeKind::Normal;
}

JunctionType ParseJunctionType(const std::string& t) {
  if (t == "traffic_light" || t == "traffic_light_right_on_red" || t == "traffic_light_unregulated")
    return JunctionType::TrafficLight;
  if (t == "priority") return JunctionType::Priority;
  if (t == "priority_stop") return JunctionType::PriorityStop;
  if (t == "allway_stop") return JunctionType::AllWayStop;
  if (t == "right_before_left" || t == "left_before_right") return JunctionType::RightBeforeLeft;
  if (t == "dead_end") return JunctionType::DeadEnd;
  if (t == "internal") return JunctionType::Internal;
  return JunctionType::Other;
}

TurnDir ParseDir(const std::string& d) {
  if (d == "s") return TurnDir::Straight;
  if (d == "l") return TurnDir::Left;
  if (d == "r") return TurnDir::Right;
  if (d == "t") return TurnDir::UTurn;
  if (d == "L") return TurnDir::PartLeft;
  if (d == "R") return TurnDir::PartRight;
  return TurnDir::Invalid;
}

LinkControl ParseLinkState(char c, bool has_tl) {
  if (has_tl) return LinkControl::Signal;
  switch (c) {
    case 'M':
      return LinkControl::Priority;
    case 'm':
    case '=':
      return LinkControl::Yield;
    case 's':
      return LinkControl::Stop;
    case 'w':
      return LinkControl::AllWayStop;
    default:
      return LinkControl::Uncontrolled;
  }
}

Vec2 ParsePair(const std::string& s, const std::string& file, const char* key) {
  auto comma = s.find(',');
  if (comma == std::string::npos)
    throw ConfigError(file, key, "expected 'x,y', got '" + s + "'", "the net's <location> is malformed");
  return {std::stod(s.substr(0, comma)), std::stod(s.substr(comma + 1))};
}

// Key of an ordered pair of junction indices.
long long NodePairKey(int a, int b) { return (static_cast<long long>(a) << 32) | static_cast<unsigned>(b); }

// The stop line across the end of `lane`: its ends, and the heading of the lane's last segment.
void PlaceStopLine(const Lane& lane, StopLine& sl) {
  const Vec2 end = lane.shape.back();
  const Vec2 prev = lane.shape[lane.shape.size() - 2];
  const Vec2 dir = (end - prev).normalized();
  const Vec2 left(-dir.y(), dir.x());
  sl.left = end + left * (0.5 * lane.width);
  sl.right = end - left * (0.5 * lane.width);
  sl.heading = std::atan2(dir.y(), dir.x());
}

void AddMarkings(RoadMap& map) {
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    const Edge& edge = map.edges[e];
    if (edge.kind != EdgeKind::Normal) continue;
    std::vector<int> drive;
    for (int l : edge.lanes)
      if (map.lanes[l].drivable && map.lanes[l].shape.size() >= 2) drive.push_back(l);
    if (drive.empty()) continue;
    const Lane& right = map.lanes[drive.front()];
    map.markings.push_back({OffsetPolyline(right.shape, -0.5 * right.width), MarkingType::Solid, MarkingColor::White});
    for (std::size_t i = 0; i + 1 < drive.size(); ++i) {
      const Lane& a = map.lanes[drive[i]];
      map.markings.push_back({OffsetPolyline(a.shape, 0.5 * a.width), MarkingType::Broken, MarkingColor::White});
    }
    const Lane& left = map.lanes[drive.back()];
    const bool two_way = edge.opposite >= 0;
    // Between opposite directions both edges share the line: draw it once.
    if (two_way && edge.opposite < static_cast<int>(e)) continue;
    map.markings.push_back({OffsetPolyline(left.shape, 0.5 * left.width), MarkingType::Solid,
                            two_way ? MarkingColor::Yellow : MarkingColor::White});
  }
}

// One ReadSumoNet call over a parsed <net>: each step reads one element kind into the map,
// in the order later steps need (edges and lanes, junctions, traffic lights, then the
// connections that refer to all of them).
class NetReader {
 public:
  NetReader(const std::string& net_file, const pugi::xml_node& net) : file_(net_file), net_(net) {
    map_.source_file = net_file;
  }

  RoadMap Read();

 private:
  void ReadElements();
  void ReadLocation();
  void ReadEdges();
  void ReadEdge(const pugi::xml_node& e);
  Lane ReadLane(const pugi::xml_node& l, EdgeKind kind, int edge_index) const;
  void LinkNeighbourLanes();
  void ReadJunctions();
  void AttachEdgesToJunctions();
  void ReadTrafficLights();
  TrafficLight ReadTrafficLight(const pugi::xml_node& t) const;
  void FindOppositeEdges();
  void ReadConnections();
  void ReadConnection(const pugi::xml_node& c);
  bool AddStopLine(const pugi::xml_node& c, const std::string& tl, int from_lane, int to_lane, Connection& con);
  void ComputeBounds();

  const std::string& file_;
  pugi::xml_node net_;
  RoadMap map_;
  std::unordered_map<std::string, int> junction_index_;  // junction id -> index
};

RoadMap NetReader::Read() {
  try {
    ReadElements();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& ex) {
    throw ConfigError(file_, "network", std::string("cannot read the network: ") + ex.what(),
                      "check that the file is a SUMO .net.xml written by netconvert");
  }
  if (map_.lanes.empty()) throw ConfigError(file_, "network", "the network has no lanes", "is this a SUMO .net.xml?");
  ComputeBounds();
  AddMarkings(map_);
  return std::move(map_);
}

void NetReader::ReadElements() {
  ReadLocation();
  ReadEdges();
  LinkNeighbourLanes();
  ReadJunctions();
  AttachEdgesToJunctions();
  ReadTrafficLights();
  map_.BuildIndex();
  FindOppositeEdges();
  ReadConnections();
}

void NetReader::ReadLocation() {
  if (auto loc = net_.child("location")) {
    Vec2 offset = ParsePair(loc.attribute("netOffset").as_string("0,0"), file_, "location.netOffset");
    map_.geo.Set(offset, loc.attribute("projParameter").as_string("!"));
  }
}

void NetReader::ReadEdges() {
  for (auto e : net_.children("edge")) ReadEdge(e);
}

// One <edge>: its lanes (rightmost first) and, for a crossing edge, the crossing.
void NetReader::ReadEdge(const pugi::xml_node& e) {
  Edge edge;
  edge.id = e.attribute("id").as_string();
  edge.kind = ParseEdgeKind(e.attribute("function").as_string("normal"));
  const int edge_index = static_cast<int>(map_.edges.size());
  for (auto l : e.children("lane")) {
    Lane lane = ReadLane(l, edge.kind, edge_index);
    edge.lanes.push_back(static_cast<int>(map_.lanes.size()));
    map_.lanes.push_back(std::move(lane));
  }
  std::sort(edge.lanes.begin(), edge.lanes.end(),
            [&](int a, int b) { return map_.lanes[a].index_in_edge < map_.lanes[b].index_in_edge; });
  if (!edge.lanes.empty()) edge.length = map_.lanes[edge.lanes.front()].length;
  if (edge.kind == EdgeKind::Crossing && !edge.lanes.empty()) {
    const Lane& cl = map_.lanes[edge.lanes.front()];
    map_.crossings.push_back({edge_index, cl.shape, cl.width});
  }
  map_.edges.push_back(std::move(edge));
}

Lane NetReader::ReadLane(const pugi::xml_node& l, EdgeKind kind, int edge_index) const {
  Lane lane;
  lane.id = l.attribute("id").as_string();
  lane.edge = edge_index;
  lane.index_in_edge = l.attribute("index").as_int();
  lane.shape = ParseShape(l.attribute("shape").as_string());
  if (lane.shape.size() < 2)
    throw ConfigError(file_, "lane " + lane.id, "lane shape has fewer than two points",
                      "regenerate the network with netconvert");
  lane.width = l.attribute("width").as_double(3.2);
  if (lane.width <= 0) lane.width = 3.2;
  lane.length = l.attribute("length").as_double(PolylineLength(lane.shape));
  lane.speed_limit = l.attribute("speed").as_double(13.89);
  lane.internal = kind == EdgeKind::Internal;
  const bool walk = kind == EdgeKind::Crossing || kind == EdgeKind::WalkingArea;
  lane.pedestrian = walk || Allows(l, "pedestrian");
  lane.drivable = !walk && Allows(l, "passenger");
  return lane;
}

void NetReader::LinkNeighbourLanes() {
  for (Edge& edge : map_.edges)
    for (std::size_t i = 0; i < edge.lanes.size(); ++i) {
      Lane& lane = map_.lanes[edge.lanes[i]];
      if (i > 0) lane.right = edge.lanes[i - 1];
      if (i + 1 < edge.lanes.size()) lane.left = edge.lanes[i + 1];
    }
}

void NetReader::ReadJunctions() {
  for (auto j : net_.children("junction")) {
    Junction junction;
    junction.id = j.attribute("id").as_string();
    junction.type = ParseJunctionType(j.attribute("type").as_string());
    junction.center = {j.attribute("x").as_double(), j.attribute("y").as_double()};
    junction.polygon = ParseShape(j.attribute("shape").as_string());
    junction_index_[junction.id] = static_cast<int>(map_.junctions.size());
    map_.junctions.push_back(std::move(junction));
  }
}

// Each edge's `from` and `to` junctions (the <edge> elements again, in the order read).
void NetReader::AttachEdgesToJunctions() {
  auto edge_nodes = net_.children("edge").begin();
  for (std::size_t i = 0; i < map_.edges.size(); ++i, ++edge_nodes) {
    auto f = junction_index_.find(edge_nodes->attribute("from").as_string());
    auto t = junction_index_.find(edge_nodes->attribute("to").as_string());
    if (f != junction_index_.end()) map_.edges[i].from_junction = f->second;
    if (t != junction_index_.end()) map_.edges[i].to_junction = t->second;
  }
}

void NetReader::ReadTrafficLights() {
  for (auto t : net_.children("tlLogic")) {
    TrafficLight tl = ReadTrafficLight(t);
    // Several programmes of one light: keep the first (the one SUMO starts with).
    bool seen = false;
    for (const auto& other : map_.traffic_lights) seen = seen || other.id == tl.id;
    if (!seen) map_.traffic_lights.push_back(std::move(tl));
  }
}

TrafficLight NetReader::ReadTrafficLight(const pugi::xml_node& t) const {
  TrafficLight tl;
  tl.id = t.attribute("id").as_string();
  tl.program_id = t.attribute("programID").as_string("0");
  tl.type = t.attribute("type").as_string("static");
  tl.offset = t.attribute("offset").as_double(0);
  for (auto p : t.children("phase")) {
    SignalPhase ph;
    ph.duration = p.attribute("duration").as_double();
    ph.min_duration = p.attribute("minDur").as_double(ph.duration);
    ph.max_duration = p.attribute("maxDur").as_double(ph.duration);
    ph.state = p.attribute("state").as_string();
    tl.num_links = std::max<int>(tl.num_links, static_cast<int>(ph.state.size()));
    tl.phases.push_back(std::move(ph));
  }
  return tl;
}

// Opposite edges: the normal edge running between the same junctions the other way.
void NetReader::FindOppositeEdges() {
  std::unordered_map<long long, int> by_nodes;
  for (std::size_t i = 0; i < map_.edges.size(); ++i)
    if (map_.edges[i].kind == EdgeKind::Normal && map_.edges[i].from_junction >= 0)
      by_nodes[NodePairKey(map_.edges[i].from_junction, map_.edges[i].to_junction)] = static_cast<int>(i);
  for (Edge& edge : map_.edges) {
    if (edge.kind != EdgeKind::Normal || edge.from_junction < 0) continue;
    auto it = by_nodes.find(NodePairKey(edge.to_junction, edge.from_junction));
    if (it != by_nodes.end()) edge.opposite = it->second;
  }
}

void NetReader::ReadConnections() {
  for (auto c : net_.children("connection")) ReadConnection(c);
}

// One <connection>: a link out of its from-lane, with a stop line when a light or a sign
// controls it.
void NetReader::ReadConnection(const pugi::xml_node& c) {
  const std::string from = c.attribute("from").as_string();
  const std::string to = c.attribute("to").as_string();
  const int from_lane = map_.FindLane(from + "_" + c.attribute("fromLane").as_string());
  const int to_lane = map_.FindLane(to + "_" + c.attribute("toLane").as_string());
  if (from_lane < 0 || to_lane < 0) return;  // e.g. links to removed lanes
  Connection con;
  con.to_lane = to_lane;
  std::string via = c.attribute("via").as_string();
  con.via_lane = via.empty() ? -1 : map_.FindLane(via);
  const std::string tl = c.attribute("tl").as_string();
  const std::string state = c.attribute("state").as_string("M");
  con.control = ParseLinkState(state.empty() ? 'M' : state[0], !tl.empty());
  con.dir = ParseDir(c.attribute("dir").as_string("s"));
  const Lane& lane = map_.lanes[from_lane];
  const bool stop_controlled =
      con.control == LinkControl::Signal || con.control == LinkControl::Stop || con.control == LinkControl::AllWayStop;
  if (stop_controlled && lane.drivable && map_.edges[lane.edge].kind == EdgeKind::Normal &&
      !AddStopLine(c, tl, from_lane, to_lane, con))
    return;
  map_.lanes[from_lane].out.push_back(con);
}

// Adds the stop line of a stop-controlled link and sets con.stop_line; false (nothing
// added, the link is dropped) when its light has no programme in this file.
bool NetReader::AddStopLine(const pugi::xml_node& c, const std::string& tl, int from_lane, int to_lane,
                            Connection& con) {
  StopLine sl;
  sl.from_lane = from_lane;
  sl.to_lane = to_lane;
  sl.via_lane = con.via_lane;
  sl.control = con.control;
  if (!tl.empty()) {
    sl.tls = map_.FindTrafficLight(tl);
    sl.link_index = c.attribute("linkIndex").as_int(-1);
    if (sl.tls < 0) return false;  // light without a programme in this file
  }
  PlaceStopLine(map_.lanes[from_lane], sl);
  con.stop_line = static_cast<int>(map_.stop_lines.size());
  map_.stop_lines.push_back(sl);
  return true;
}

void NetReader::ComputeBounds() {
  bool first = true;
  for (const Lane& lane : map_.lanes)
    for (const Vec2& p : lane.shape) {
      if (first) {
        map_.bounds.min = map_.bounds.max = p;
        first = false;
      }
      map_.bounds.Extend(p);
    }
}

}  // namespace

RoadMap ReadSumoNet(const std::string& net_file) {
  namespace fs = std::filesystem;
  if (!fs::exists(net_file))
    throw ConfigError(net_file, "network", "file not found",
                      "give a bundled town name (town01, town02, town03) or a path to a .net.xml");
  pugi::xml_document doc;
  pugi::xml_parse_result res = doc.load_file(net_file.c_str());
  if (!res)
    throw ConfigError(net_file, "network",
                      std::string("not valid XML: ") + res.description() + " at byte " + std::to_string(res.offset),
                      "regenerate the network with netconvert");
  pugi::xml_node net = doc.child("net");
  if (!net) throw ConfigError(net_file, "network", "no <net> root element", "is this a SUMO .net.xml?");
  return NetReader(net_file, net).Read();
}

}  // namespace sd
