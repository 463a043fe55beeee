// SUMO's net cut to the episode's route corridor (sumo_bridge/net_crop.hpp): `auto` leaves
// the bundled towns whole; on a 6 x 0.4 km grid it cuts, keeps every route edge and the lights
// near the route as they are, caches the cut, and an episode drives on it with its traffic.
#include "sumo_bridge/net_crop.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "core/runtime_failure.hpp"
#include "sumo_bridge/sumo_sim.hpp"
#include "sumo_bridge/town_loader.hpp"
#include "tests/sumo_bridge/scripted_ego.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;
const std::string kNetworks = std::string(SD_SOURCE_DIR) + "/networks/";

// A 31 x 3 grid of 200 m blocks (6 x 0.4 km), signalised, with sidewalks and crossings, as
// scripts/make_large_net makes its grid; once per test process.
std::string LongGrid() {
  const fs::path net = sd_test::TestTempRootPath() / "long_grid.net.xml";
  if (!fs::exists(net)) {
    const std::string cmd =
        "netgenerate --grid --grid.x-number 31 --grid.y-number 3 --grid.length 200 -L 1 -S 13.89 --seed 42 "
        "-j traffic_light --sidewalks.guess true --sidewalks.guess.max-speed 17 --crossings.guess true "
        "--crossings.guess.speed-threshold 17 --walkingareas true --tls.default-type static --no-turnarounds true "
        "--no-warnings true -o " +
        net.string() + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  return net.string();
}

// netgenerate names a grid of more than 26 columns AA..BE (west to east), rows 0..2.
const std::vector<std::string> kRoute = {"AA0AB0", "AB0AC0", "AC0AD0"};  // 600 m along its south-west side

TrafficConfig CropConfig(const std::string& cache) {
  TrafficConfig c;
  c.spawn_radius = 300;
  c.net_crop_cache = cache;
  return c;
}

int NormalEdges(const RoadMap& map) {
  return static_cast<int>(
      std::count_if(map.edges.begin(), map.edges.end(), [](const Edge& e) { return e.kind == EdgeKind::Normal; }));
}

TEST(NetCrop, AutoKeepsTheBundledTownsWhole) {
  for (const std::string town : {"town01", "town03"}) {
    const std::string net = kNetworks + town + "/" + town + ".net.xml";
    const auto model = LoadTown(net);
    EXPECT_FALSE(CropsNet(model->map, net, TrafficConfig{})) << town;
    const RoadMap& map = model->map;
    const auto first = std::find_if(map.edges.begin(), map.edges.end(), [&](const Edge& e) {
      return e.kind == EdgeKind::Normal && map.lanes[e.lanes.back()].drivable && e.length > 20;
    });
    ASSERT_NE(first, map.edges.end()) << town;
    NetCropper cropper(map, net, TrafficConfig{});
    const NetCrop crop = cropper.For(BuildRoute(map, {first->id}, "r"));
    EXPECT_TRUE(crop.whole) << town;
    EXPECT_EQ(crop.file, net) << town;
  }
}

TEST(NetCrop, OnNeedsARadiusAndUnknownValuesAreConfigErrors) {
  const auto model = LoadTown(kNetworks + "town01/town01.net.xml");
  TrafficConfig c;
  c.net_crop = "on";
  EXPECT_TRUE(CropsNet(model->map, "town01.net.xml", c)) << "on cuts even a small net";
  c.spawn_radius = 0;
  EXPECT_THROW(CropsNet(model->map, "town01.net.xml", c), ConfigError);
  c.spawn_radius = 300;
  c.route_files = {"/x.rou.xml"};
  EXPECT_THROW(CropsNet(model->map, "town01.net.xml", c), ConfigError);
  c.net_crop = "auto";
  EXPECT_FALSE(CropsNet(model->map, "town01.net.xml", c));
  c.net_crop = "yes";
  try {
    CropsNet(model->map, "town01.net.xml", c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("traffic.net_crop"), std::string::npos) << e.what();
  }
}

TEST(NetCrop, AutoCutsALongGridToTheCorridorAndCachesTheCut) {
  const std::string net = LongGrid();
  const auto model = LoadTown(net);
  const RoadMap& map = model->map;
  const fs::path cache = sd_test::TestTempDir("net_crop_cache");
  NetCropper cropper(map, net, CropConfig(cache.string()));
  ASSERT_TRUE(cropper.crops());
  const Route route = BuildRoute(map, kRoute, "r");
  const NetCrop crop = cropper.For(route);
  ASSERT_FALSE(crop.whole);
  EXPECT_EQ(fs::path(crop.file).parent_path(), cache);
  const int kept = static_cast<int>(std::count(crop.has_edge.begin(), crop.has_edge.end(), true));
  EXPECT_GT(kept, 20);
  EXPECT_LT(kept, NormalEdges(map) / 2);
  for (const std::string& e : kRoute) EXPECT_TRUE(crop.has_edge[map.FindEdge(e)]) << e;
  EXPECT_FALSE(crop.has_edge[map.FindEdge("BD0BE0")]) << "5.8 km away";
  EXPECT_TRUE(crop.same_light[map.FindTrafficLight("AB0")]) << "a light on the route";
  EXPECT_FALSE(crop.same_light[map.FindTrafficLight("BD1")]) << "not in the cut";
  // Cached: the same route reuses the file; another one gets its own.
  const auto written = fs::last_write_time(crop.file);
  EXPECT_EQ(cropper.For(route).file, crop.file);
  EXPECT_EQ(fs::last_write_time(crop.file), written);
  const NetCrop other = cropper.For(BuildRoute(map, {"BA0BB0", "BB0BC0"}, "far"));
  EXPECT_NE(other.file, crop.file);
  EXPECT_TRUE(other.has_edge[map.FindEdge("BB0BC0")]);
  EXPECT_FALSE(other.has_edge[map.FindEdge("AA0AB0")]);
}

// A corridor of more than half the net: `auto` keeps the whole net (little to gain), `on` cuts.
TEST(NetCrop, AutoKeepsTheWholeNetWhenTheCorridorIsMostOfIt) {
  const std::string net = LongGrid();
  const auto model = LoadTown(net);
  const RoadMap& map = model->map;
  TrafficConfig config = CropConfig(sd_test::TestTempDir("net_crop_most").string());
  config.spawn_radius = 2500;
  const Route route = BuildRoute(map, kRoute, "r");
  const double fraction =
      static_cast<double>(CorridorEdges(map, JunctionEdges(map), route, config.spawn_radius + kCorridorMargin).size()) /
      NormalEdges(map);
  ASSERT_GT(fraction, kCropAutoMaxFraction);
  ASSERT_LT(fraction, 1.0);
  EXPECT_TRUE(NetCropper(map, net, config).For(route).whole);
  config.net_crop = "on";
  EXPECT_FALSE(NetCropper(map, net, config).For(route).whole);
}

// An episode on the cut net: SUMO holds only the corridor, the ego drives its route, the
// background lives, the lights near the route are read, and with lights off every light SUMO
// has is off.
TEST(NetCrop, AnEpisodeDrivesOnTheCutNet) {
  const std::string net = LongGrid();
  TrafficConfig config = CropConfig(sd_test::TestTempDir("net_crop_episode").string());
  config.vehicles = 8;
  config.pedestrians = 8;
  config.signal_mode = "static";  // our programmes for the cut net's lights
  auto sim = MakeTrafficSim(net, config);
  const auto model = sim->town();  // outlives sim
  const RoadMap& map = model->map;
  const Route route = BuildRoute(map, kRoute, "r");
  int lit = 0, max_vehicles = 0;
  sd_test::DriveScriptedEgo(*sim, route, 3, 10.0, 8.0, 200, 10.0, [&](const sd_test::ScriptedEgoTick& k) {
    for (SignalState s : k.world->stop_lines) lit += s != SignalState::None ? 1 : 0;
    int v = 0, p = 0;
    sim->Population(&v, &p);
    max_vehicles = std::max(max_vehicles, v);
  });
  int sumo_edges = 0;
  for (const std::string& id : libsumo::Edge::getIDList()) sumo_edges += id[0] != ':' ? 1 : 0;
  EXPECT_LT(sumo_edges, NormalEdges(map) / 2) << "SUMO holds the cut net";
  EXPECT_GT(lit, 0) << "the lights near the route are read";
  EXPECT_GE(max_vehicles, 4);
  EXPECT_EQ(sim->FindRoute("AA0AB0", "BD0BE0").back(), "BD0BE0") << "routes on the whole map";

  sim.reset();  // libsumo: one simulation per process
  config.signal_mode = "off";
  auto dark = MakeTrafficSim(net, config);
  EgoState ego;
  ego.pose = {route.waypoints[5].position.x(), route.waypoints[5].position.y(), route.waypoints[5].yaw};
  dark->Reset(1, route, ego);
  const std::vector<std::string> lights = libsumo::TrafficLight::getIDList();
  ASSERT_FALSE(lights.empty());
  for (const std::string& id : lights)
    EXPECT_EQ(libsumo::TrafficLight::getRedYellowGreenState(id).find_first_not_of("Oo"), std::string::npos) << id;
}

TEST(NetCrop, ANetconvertFailureNamesTheNetAndWhatItSaid) {
  const auto model = LoadTown(LongGrid());
  const fs::path dir = sd_test::TestTempDir("net_crop_bad");
  const fs::path bad = dir / "broken.net.xml";
  std::ofstream(bad) << "<net version=\"1.9\"><edge id=\"AA0AB0\"";
  const std::vector<int> edges = {model->map.FindEdge("AA0AB0")};
  ASSERT_GE(edges[0], 0);
  try {
    CropNet(model->map, bad.string(), 1, edges, (dir / "cache").string());
    ADD_FAILURE() << "no RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad.string()), std::string::npos) << what;
    EXPECT_NE(what.find("netconvert"), std::string::npos) << what;
    EXPECT_NE(what.find("rror"), std::string::npos) << "netconvert's own words: " << what;
  }
  EXPECT_TRUE(fs::is_empty(dir / "cache")) << "nothing half-written is left";
}

}  // namespace
}  // namespace sd
