// Where background traffic spawns (sumo_bridge/spawn_area.hpp): every edge of the bundled
// towns under the default radius, and only the edges near the route on a 3.3 x 3.3 km grid,
// in the real backend too.
#include "sumo_bridge/spawn_area.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>

#include "core/route_builder.hpp"
#include "sumo_bridge/sumo_sim.hpp"
#include "sumo_bridge/town_loader.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

const std::string kNetworks = std::string(SD_SOURCE_DIR) + "/networks/";

// Every normal edge with a drivable lane (what the backend spawns cars on, before its 10 m cut).
std::vector<int> CarEdges(const RoadMap& map) {
  std::vector<int> pool;
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    const Edge& edge = map.edges[e];
    if (edge.kind != EdgeKind::Normal) continue;
    if (std::any_of(edge.lanes.begin(), edge.lanes.end(), [&](int l) { return map.lanes[l].drivable; }))
      pool.push_back(static_cast<int>(e));
  }
  return pool;
}

// The edge lists of a town's routes.yaml ("edges: [A, B, ...]" lines).
std::vector<std::vector<std::string>> TownRoutes(const std::string& town) {
  std::ifstream in(kNetworks + town + "/routes.yaml");
  std::vector<std::vector<std::string>> routes;
  const std::regex line(R"(edges: \[(.*)\])"), id(R"([^,\s]+)");
  for (std::string s; std::getline(in, s);) {
    std::smatch m;
    if (!std::regex_search(s, m, line)) continue;
    const std::string list = m[1];
    routes.emplace_back();
    for (auto it = std::sregex_iterator(list.begin(), list.end(), id); it != std::sregex_iterator(); ++it)
      routes.back().push_back(it->str());
  }
  return routes;
}

// m from the lane polyline to the nearest waypoint (all of them, not the function's samples).
double DistanceToRoute(const Polyline& shape, const Route& route) {
  double best = 1e18;
  for (const RouteWaypoint& w : route.waypoints)
    best = std::min(best, ProjectOntoPolyline(shape, w.position).distance());
  return best;
}

// A 12 x 12 grid of 300 m blocks with sidewalks, made once per test process.
std::string GridNet() {
  const std::filesystem::path net = sd_test::TestTempRootPath() / "spawn_grid.net.xml";
  if (!std::filesystem::exists(net)) {
    const std::string cmd =
        "netgenerate --grid --grid.x-number 12 --grid.y-number 12 --grid.length 300 -L 1 -S 13.89 "
        "--no-turnarounds true --sidewalks.guess true --no-warnings true -o " +
        net.string() + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  return net.string();
}

TEST(SpawnArea, TheDefaultRadiusKeepsEveryEdgeOfTheBundledTowns) {
  const double radius = TrafficConfig{}.spawn_radius;
  for (const std::string town : {"town01", "town03"}) {
    const auto model = LoadTown(kNetworks + town + "/" + town + ".net.xml");
    const RoadMap& map = model->map;
    const std::vector<int> pool = CarEdges(map);
    const auto routes = TownRoutes(town);
    ASSERT_GE(routes.size(), 6u) << town;
    for (const auto& edges : routes)
      EXPECT_EQ(EdgesNearRoute(map, pool, BuildRoute(map, edges, "r"), radius), pool) << town << " " << edges.front();
  }
}

TEST(SpawnArea, KeepsOnlyTheEdgesNearTheRouteInTheirOrder) {
  const auto model = LoadTown(GridNet());
  const RoadMap& map = model->map;
  const std::vector<int> pool = CarEdges(map);
  const Route route = BuildRoute(map, {"A0B0", "B0C0"}, "corner");
  const double radius = 400;
  const std::vector<int> near = EdgesNearRoute(map, pool, route, radius);
  ASSERT_GE(near.size(), 10u);
  EXPECT_LT(near.size(), pool.size() / 4);
  EXPECT_TRUE(std::includes(pool.begin(), pool.end(), near.begin(), near.end()));  // a subsequence
  for (int e : pool) {
    const double d = DistanceToRoute(map.lanes[map.edges[e].lanes.front()].shape, route);
    const bool kept = std::find(near.begin(), near.end(), e) != near.end();
    if (kept) {
      EXPECT_LE(d, radius) << map.edges[e].id;
    } else {  // the route is sampled every ~10 m: an edge up to 5 m nearer may be missed
      EXPECT_GT(d, radius - 5.0) << map.edges[e].id;
    }
  }
  EXPECT_EQ(EdgesNearRoute(map, pool, route, 0), pool) << "radius 0: anywhere";
  EXPECT_EQ(EdgesNearRoute(map, pool, BuildRoute(map, {"A0B0"}, "one"), 0.01), pool) << "one edge near: anywhere";
}

// The backend's spawns: every background vehicle's trip and every pedestrian's first edge
// lie within spawn_radius of the ego's route; with 0 some do not.
TEST(SpawnArea, TheBackendSpawnsNearTheRoute) {
  for (const double radius : {400.0, 0.0}) {
    TrafficConfig config;
    config.vehicles = 20;
    config.pedestrians = 10;
    config.spawn_radius = radius;
    auto sim = MakeTrafficSim(GridNet(), config);
    const RoadMap& map = sim->map();
    const Route route = BuildRoute(map, {"A0B0", "B0C0"}, "corner");
    EgoState ego;
    ego.pose = {route.waypoints[5].position.x(), route.waypoints[5].position.y(), route.waypoints[5].yaw};
    sim->Reset(7, route, ego);
    double farthest = 0;
    auto far = [&](const std::string& edge) {
      const int e = map.FindEdge(edge);
      ASSERT_GE(e, 0) << edge;
      farthest = std::max(farthest, DistanceToRoute(map.lanes[map.edges[e].lanes.front()].shape, route));
    };
    int vehicles = 0;
    for (const std::string& id : libsumo::Vehicle::getIDList()) {
      if (id == "ego") continue;
      const std::vector<std::string> trip = libsumo::Vehicle::getRoute(id);
      ASSERT_FALSE(trip.empty()) << id;
      far(trip.front());
      far(trip.back());
      ++vehicles;
    }
    for (const std::string& id : libsumo::Person::getIDList()) far(libsumo::Person::getEdges(id, 0).front());
    EXPECT_GE(vehicles, 10) << "radius " << radius;
    if (radius > 0) {
      EXPECT_LE(farthest, radius);
    } else {
      EXPECT_GT(farthest, 1000.0) << "spawned anywhere on the 3.3 km grid";
    }
  }
}

}  // namespace
}  // namespace sd
