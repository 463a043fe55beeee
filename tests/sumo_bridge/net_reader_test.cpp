// Tests for sumo_bridge/net_reader on the bundled towns (and a real Bologna network when
// present): element counts against an independent pugixml count of the same file, stop
// lines, junction types, markings, geo reference, and errors that name the file.
#include "sumo_bridge/net_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <set>
#include <string>

#include "core/config_error.hpp"
#include "tests/shared_data.hpp"

namespace sd {
namespace {

std::string Town(const std::string& name) {
  return std::string(SD_SOURCE_DIR) + "/networks/" + name + "/" + name + ".net.xml";
}

bool IsNormal(const pugi::xml_node& edge) {
  const std::string fn = edge.attribute("function").as_string("normal");
  return fn == "normal";
}

// Counts of the file, read with pugixml independently of the reader.
struct FileCounts {
  int normal_edges = 0, normal_lanes = 0, tls = 0, signal_connections = 0, crossings = 0;
  int junctions = 0, priority_stop = 0, allway_stop = 0;
};

FileCounts CountFile(const std::string& path) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(path.c_str())) << path;
  const pugi::xml_node net = doc.child("net");
  FileCounts c;
  std::set<std::string> normal, tls;
  for (const pugi::xml_node e : net.children("edge")) {
    if (std::string(e.attribute("function").as_string()) == "crossing") ++c.crossings;
    if (!IsNormal(e)) continue;
    ++c.normal_edges;
    normal.insert(e.attribute("id").as_string());
    for (const pugi::xml_node l : e.children("lane")) {
      (void)l;
      ++c.normal_lanes;
    }
  }
  for (const pugi::xml_node t : net.children("tlLogic")) tls.insert(t.attribute("id").as_string());
  c.tls = static_cast<int>(tls.size());
  for (const pugi::xml_node k : net.children("connection"))
    if (k.attribute("tl") && normal.count(k.attribute("from").as_string())) ++c.signal_connections;
  for (const pugi::xml_node j : net.children("junction")) {
    ++c.junctions;
    const std::string type = j.attribute("type").as_string();
    c.priority_stop += type == "priority_stop" ? 1 : 0;
    c.allway_stop += type == "allway_stop" ? 1 : 0;
  }
  return c;
}

int CountStopLines(const RoadMap& m, LinkControl control) {
  return static_cast<int>(
      std::count_if(m.stop_lines.begin(), m.stop_lines.end(), [&](const StopLine& s) { return s.control == control; }));
}

int CountNormalEdges(const RoadMap& m) {
  return static_cast<int>(
      std::count_if(m.edges.begin(), m.edges.end(), [](const Edge& e) { return e.kind == EdgeKind::Normal; }));
}

int CountNormalLanes(const RoadMap& m) {
  int n = 0;
  for (const Lane& l : m.lanes) n += m.edges[l.edge].kind == EdgeKind::Normal ? 1 : 0;
  return n;
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadSumoNet(path);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  return "";
}

// A file in the temp folder, removed at the end of the test.
struct TempFile {
  std::string path;
  TempFile(const std::string& name, const std::string& text) {
    path = (std::filesystem::temp_directory_path() / ("sd_net_reader_" + std::to_string(::getpid()) + "_" + name))
               .string();
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

TEST(NetReader, Town01CountsMatchTheFile) {
  const std::string path = Town("town01");
  const RoadMap m = ReadSumoNet(path);
  const FileCounts c = CountFile(path);
  EXPECT_EQ(m.source_file, path);
  EXPECT_EQ(CountNormalEdges(m), c.normal_edges);
  EXPECT_EQ(CountNormalLanes(m), c.normal_lanes);
  EXPECT_EQ(static_cast<int>(m.traffic_lights.size()), c.tls);
  EXPECT_EQ(CountStopLines(m, LinkControl::Signal), c.signal_connections);
  EXPECT_EQ(static_cast<int>(m.junctions.size()), c.junctions);
  EXPECT_EQ(static_cast<int>(m.crossings.size()), c.crossings);
  // The generator's numbers (networks/generate_towns.py, seed 42).
  EXPECT_EQ(c.normal_edges, 62);
  EXPECT_EQ(c.normal_lanes, 124);
  EXPECT_EQ(c.tls, 16);
  EXPECT_EQ(c.signal_connections, 132);
  EXPECT_EQ(CountNormalEdges(m), 62);
  EXPECT_EQ(CountStopLines(m, LinkControl::Signal), 132);
}

TEST(NetReader, Town01StructureIsConsistent) {
  const RoadMap m = ReadSumoNet(Town("town01"));
  for (int i = 0; i < static_cast<int>(m.edges.size()); ++i) EXPECT_EQ(m.FindEdge(m.edges[i].id), i);
  for (int i = 0; i < static_cast<int>(m.lanes.size()); ++i) {
    const Lane& l = m.lanes[i];
    ASSERT_EQ(m.FindLane(l.id), i);
    EXPECT_GE(l.shape.size(), 2u);
    EXPECT_GT(l.width, 0.0);
    EXPECT_EQ(l.internal, m.edges[l.edge].kind == EdgeKind::Internal);
    // (Walking areas are polygons; their length is not along the shape.)
    if (l.drivable) {
      EXPECT_NEAR(l.length, PolylineLength(l.shape), 0.05 * l.length + 1.0) << l.id;
    }
    for (const Connection& c : l.out) {
      ASSERT_GE(c.to_lane, 0);
      if (c.stop_line >= 0) {
        const StopLine& s = m.stop_lines[c.stop_line];
        EXPECT_EQ(s.from_lane, i);
        EXPECT_EQ(s.to_lane, c.to_lane);
      }
    }
  }
  // Normal edges have a rightmost sidewalk (pedestrian only) and a car lane.
  int drivable_normal = 0;
  for (const Lane& l : m.lanes) drivable_normal += l.drivable && !l.internal ? 1 : 0;
  EXPECT_EQ(drivable_normal, 62);
  for (const StopLine& s : m.stop_lines) {
    ASSERT_GE(s.tls, 0);
    const TrafficLight& tl = m.traffic_lights[s.tls];
    EXPECT_GE(s.link_index, 0);
    EXPECT_LT(s.link_index, tl.num_links);
    EXPECT_TRUE(m.lanes[s.from_lane].drivable);
    // The line sits at the end of its lane, across it.
    const Lane& from = m.lanes[s.from_lane];
    EXPECT_NEAR((s.center() - from.shape.back()).norm(), 0.0, 1e-6);
    EXPECT_NEAR((s.left - s.right).norm(), from.width, 1e-6);
  }
  for (const TrafficLight& tl : m.traffic_lights) {
    EXPECT_FALSE(tl.phases.empty()) << tl.id;
    for (const SignalPhase& p : tl.phases) EXPECT_EQ(static_cast<int>(p.state.size()), tl.num_links);
  }
  EXPECT_LT(m.bounds.min.x(), m.bounds.max.x());
  EXPECT_LT(m.bounds.min.y(), m.bounds.max.y());
}

TEST(NetReader, Town01GeoReference) {
  const RoadMap m = ReadSumoNet(Town("town01"));
  ASSERT_TRUE(m.geo.valid());
  const Vec2 mid = (m.bounds.min + m.bounds.max) * 0.5;
  const LatLon ll = m.geo.ToGeo(mid);
  EXPECT_NEAR(ll.lat, 48.13, 0.01);
  EXPECT_NEAR(ll.lon, 11.55, 0.015);
  // netOffset -690000,-5334000: map (0,0) is UTM 32N (690000 E, 5334000 N).
  const LatLon origin = m.geo.ToGeo({0, 0});
  EXPECT_NEAR(origin.lat, 48.130869706, 1e-6);
  EXPECT_NEAR(origin.lon, 11.553626688, 1e-6);
  const Vec2 back = m.geo.FromGeo(ll);
  EXPECT_NEAR((back - mid).norm(), 0.0, 0.01);
}

TEST(NetReader, Town02HasStopAndAllWayStopLines) {
  const std::string path = Town("town02");
  const RoadMap m = ReadSumoNet(path);
  const FileCounts c = CountFile(path);
  EXPECT_EQ(CountNormalEdges(m), c.normal_edges);
  EXPECT_EQ(CountStopLines(m, LinkControl::Signal), c.signal_connections);
  ASSERT_GT(c.priority_stop, 0);
  ASSERT_GT(c.allway_stop, 0);
  int priority_stop = 0, allway_stop = 0;
  for (const Junction& j : m.junctions) {
    priority_stop += j.type == JunctionType::PriorityStop ? 1 : 0;
    allway_stop += j.type == JunctionType::AllWayStop ? 1 : 0;
  }
  EXPECT_EQ(priority_stop, c.priority_stop);
  EXPECT_EQ(allway_stop, c.allway_stop);
  EXPECT_GT(CountStopLines(m, LinkControl::Stop), 0);
  EXPECT_GT(CountStopLines(m, LinkControl::AllWayStop), 0);
  for (const StopLine& s : m.stop_lines) {
    if (s.control == LinkControl::Signal) continue;
    EXPECT_EQ(s.tls, -1);
    // A sign's stop line ends a lane into a stop junction.
    const int j = m.edges[m.lanes[s.from_lane].edge].to_junction;
    ASSERT_GE(j, 0);
    const JunctionType want = s.control == LinkControl::Stop ? JunctionType::PriorityStop : JunctionType::AllWayStop;
    EXPECT_EQ(m.junctions[j].type, want) << m.junctions[j].id;
  }
}

TEST(NetReader, Town03HasBrokenAndYellowMarkings) {
  const std::string path = Town("town03");
  const RoadMap m = ReadSumoNet(path);
  const FileCounts c = CountFile(path);
  EXPECT_EQ(CountNormalEdges(m), c.normal_edges);
  EXPECT_EQ(CountNormalLanes(m), c.normal_lanes);
  EXPECT_EQ(CountStopLines(m, LinkControl::Signal), c.signal_connections);
  EXPECT_EQ(static_cast<int>(m.traffic_lights.size()), c.tls);
  // Some edge has two or more car lanes, with neighbour links.
  bool multi = false;
  for (const Edge& e : m.edges) {
    int cars = 0;
    for (int l : e.lanes) cars += m.lanes[l].drivable ? 1 : 0;
    multi = multi || (e.kind == EdgeKind::Normal && cars >= 2);
  }
  EXPECT_TRUE(multi);
  int broken = 0, yellow = 0;
  for (const LaneMarking& k : m.markings) {
    EXPECT_GE(k.line.size(), 2u);
    broken += k.type == MarkingType::Broken ? 1 : 0;
    yellow += k.color == MarkingColor::Yellow ? 1 : 0;
  }
  EXPECT_GT(broken, 0);
  EXPECT_GT(yellow, 0);
}

TEST(NetReader, MissingFileNamesIt) {
  const std::string path = std::string(SD_SOURCE_DIR) + "/networks/no_such_town.net.xml";
  const std::string msg = ErrorOf(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(NetReader, GarbledFileNamesIt) {
  const TempFile junk("garbled.net.xml", "<net><edge");
  const std::string msg = ErrorOf(junk.path);
  EXPECT_NE(msg.find(junk.path), std::string::npos) << msg;
  EXPECT_NE(msg.find("XML"), std::string::npos) << msg;
}

TEST(NetReader, NotANetNamesIt) {
  const TempFile foo("foo.net.xml", "<foo/>");
  const std::string msg = ErrorOf(foo.path);
  EXPECT_NE(msg.find(foo.path), std::string::npos) << msg;
  EXPECT_NE(msg.find("<net>"), std::string::npos) << msg;
  const TempFile empty("empty.net.xml", "<net/>");
  const std::string none = ErrorOf(empty.path);
  EXPECT_NE(none.find(empty.path), std::string::npos) << none;
  EXPECT_NE(none.find("no lanes"), std::string::npos) << none;
}

TEST(NetReader, BadLaneShapeNamesTheFile) {
  const TempFile bad("badshape.net.xml",
                     "<net><edge id=\"e\"><lane id=\"e_0\" index=\"0\" shape=\"0,0\"/></edge></net>");
  const std::string msg = ErrorOf(bad.path);
  EXPECT_NE(msg.find(bad.path), std::string::npos) << msg;
  EXPECT_NE(msg.find("e_0"), std::string::npos) << msg;
  const TempFile nums("badnum.net.xml",
                      "<net><edge id=\"e\"><lane id=\"e_0\" index=\"0\" shape=\"0,0 x,1\"/></edge></net>");
  EXPECT_NE(ErrorOf(nums.path).find(nums.path), std::string::npos);
}

TEST(NetReader, RealBolognaNetwork) {
  const std::string path = sd_test::SharedFile("real-networks/bologna_acosta_peds/bologna_acosta_peds.net.xml");
  if (path.empty()) GTEST_SKIP() << "bologna_acosta_peds.net.xml not found under ../shared or SUMODRIVE_SHARED_DIR";
  const RoadMap m = ReadSumoNet(path);
  const FileCounts c = CountFile(path);
  EXPECT_GT(static_cast<int>(m.crossings.size()), 100);
  EXPECT_EQ(static_cast<int>(m.crossings.size()), c.crossings);
  EXPECT_GT(CountStopLines(m, LinkControl::Signal), 0);
  EXPECT_EQ(CountNormalEdges(m), c.normal_edges);
  EXPECT_EQ(static_cast<int>(m.traffic_lights.size()), c.tls);
  ASSERT_TRUE(m.geo.valid());
  const LatLon ll = m.geo.ToGeo((m.bounds.min + m.bounds.max) * 0.5);
  EXPECT_NEAR(ll.lat, 44.5, 0.2);  // Bologna
  EXPECT_NEAR(ll.lon, 11.3, 0.2);
}

}  // namespace
}  // namespace sd
