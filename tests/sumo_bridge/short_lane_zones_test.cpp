// The stretches of a route where SUMO drives the ego itself (lanes shorter than a tick's
// travel), and the Bologna abort they prevent: the ego driven over the 0.24 m edge 87[1][1]
// with cars following it, which SUMO 1.15 aborted on with moveToXY every time.
#include "sumo_bridge/short_lane_zones.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <cmath>

#include "core/route_builder.hpp"
#include "sumo_bridge/net_reader.hpp"
#include "sumo_bridge/sumo_sim.hpp"
#include "tests/shared_data.hpp"
#include "tests/sumo_bridge/scripted_ego.hpp"
#include "tests/temp_dir.hpp"
#include "tests/test_networks.hpp"

namespace sd {
namespace {

// A one-way street A (100 m) - T (0.3 m) - B (100 m).
std::string ShortEdgeNet() {
  const std::filesystem::path dir = sd_test::TestTempDir("short_lane_zones");
  return sd_test::Netconvert(
             dir, "s",
             "<nodes>\n  <node id=\"n0\" x=\"0\" y=\"0\"/>\n  <node id=\"n1\" x=\"100\" y=\"0\"/>\n"
             "  <node id=\"n2\" x=\"100.3\" y=\"0\"/>\n  <node id=\"n3\" x=\"200\" y=\"0\"/>\n</nodes>\n",
             "<edges>\n  <edge id=\"A\" from=\"n0\" to=\"n1\"/>\n  <edge id=\"T\" from=\"n1\" to=\"n2\"/>\n"
             "  <edge id=\"B\" from=\"n2\" to=\"n3\"/>\n</edges>\n")
      .string();
}

TEST(ShortLaneZones, OpenBeforeAShortEdgeAndCloseOnceTheBackHasLeftIt) {
  const RoadMap map = ReadSumoNet(ShortEdgeNet());
  const Route route = BuildRoute(map, {"A", "T", "B"}, "short");
  double t_begin = -1, t_end = -1;  // the route's arc over T's lane (or the gap it leaves)
  for (std::size_t k = 1; k < route.waypoints.size(); ++k) {
    const bool on_a = map.edges[map.lanes[route.waypoints[k - 1].lane].edge].id == "A";
    if (on_a && map.edges[map.lanes[route.waypoints[k].lane].edge].id != "A") t_begin = route.waypoints[k - 1].s;
    if (t_begin >= 0 && t_end < 0 && map.edges[map.lanes[route.waypoints[k].lane].edge].id == "B")
      t_end = route.waypoints[k].s;
  }
  ASSERT_GT(t_begin, 90.0);
  ASSERT_GT(t_end, t_begin);
  const std::vector<ArcInterval> zones = ShortLaneZones(map, route, 4.6);
  ASSERT_FALSE(zones.empty());
  EXPECT_FALSE(InShortLaneZone(zones, 20.0));
  EXPECT_FALSE(InShortLaneZone(zones, t_begin - 2.5));
  EXPECT_TRUE(InShortLaneZone(zones, t_begin - 1.5));
  EXPECT_TRUE(InShortLaneZone(zones, t_end + 4.6 + 0.5));  // the back is still within 1 m of T
  EXPECT_FALSE(InShortLaneZone(zones, t_end + 4.6 + 1.5));
  EXPECT_FALSE(InShortLaneZone(zones, 180.0));
}

// Ten cars follow the ego over 87[1][1] (flow vehicles on its route); the ego replayed along
// its waypoints at 8 m/s. SUMO must survive, have the ego on a lane every tick, within 1.5 m
// of where we put its front, and count it in the zone too.
TEST(ShortLaneZones, EgoCrossesBolognasQuarterMetreEdgeWithFollowers) {
  const std::string net = sd_test::SharedFile("real-networks/bologna_acosta_peds/bologna_acosta_peds.net.xml");
  if (net.empty()) GTEST_SKIP() << "the Bologna net is not in ../shared (README, Real cities)";
  const std::vector<std::string> edges = {"87[0]", "20001+87[1][0]", "87[1][1]", "m90", "89[0]"};
  const std::filesystem::path dir = sd_test::TestTempDir("short_lane_bologna");
  std::string flows = "<routes>\n  <route id=\"follow\" edges=\"";
  for (const std::string& e : edges) flows += e + " ";
  flows +=
      "\"/>\n  <flow id=\"f\" route=\"follow\" begin=\"1\" end=\"40\" period=\"2\" departLane=\"best\" "
      "departSpeed=\"max\"/>\n</routes>\n";
  sd_test::WriteText(dir / "follow.rou.xml", flows);
  TrafficConfig c;
  c.vehicles = c.pedestrians = 0;
  c.route_files = {(dir / "follow.rou.xml").string()};
  auto sim = MakeTrafficSim(net, c);
  const Route route = BuildRoute(sim->map(), edges, "bologna_short");
  const std::vector<ArcInterval> zones = ShortLaneZones(sim->map(), route, EgoState{}.length);
  int in_zone = 0;
  sd_test::DriveScriptedEgo(*sim, route, 0, 5, 8.0, 400, 5, [&](const sd_test::ScriptedEgoTick& k) {
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition("ego");
    EXPECT_LT(std::hypot(p.x - k.front.x(), p.y - k.front.y()), 1.5) << "tick " << k.t << " on " << k.lane;
    in_zone += InShortLaneZone(zones, k.s + 0.5 * k.ego->length);
  });
  EXPECT_GT(in_zone, 5) << "the ego never drove through the zone of 87[1][1]";
}

}  // namespace
}  // namespace sd
