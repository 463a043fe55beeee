// The routes-file reader: every malformed file is a ConfigError naming the file and the
// route's key, never a raw yaml-cpp conversion error (the fuzz target
// tests/fuzz/routes_reader_fuzz.cpp found such escapes). Route planning on a street that
// netgenerate makes with turnaround links at its dead ends: a given U-turn exits 2 naming the
// route and link; random routes skip U-turns and count them.
#include "experiments/route_set.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/config_error.hpp"
#include "sumo_bridge/sumo_sim.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {
namespace fs = std::filesystem;

// The key of the error that reading `text` as a routes file gives ("accepted" when none).
std::string KeyOfError(const std::string& text) {
  const fs::path file = sd_test::TestTempRootPath() / "routes.yaml";
  std::ofstream(file) << text;
  try {
    ReadRouteFile(file.string());
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.key();
  }
  return "accepted";
}

TEST(ReadRouteFile, MalformedFilesNameTheFileAndKey) {
  EXPECT_EQ(KeyOfError("just a scalar\n"), "routes");
  EXPECT_EQ(KeyOfError("[1, 2]\n"), "routes");
  EXPECT_EQ(KeyOfError("routes: 3\n"), "routes");
  EXPECT_EQ(KeyOfError("routes: [{id: [1, 2], edges: [a, b]}]\n"), "routes[0].id");
  EXPECT_EQ(KeyOfError("routes: [{id: r, edges: [a, {x: 1}]}]\n"), "routes[0].edges");
  EXPECT_EQ(KeyOfError("routes: [{id: r, split: [x], edges: [a]}]\n"), "routes[0].split");
  EXPECT_EQ(KeyOfError("routes: [{id: r, split: val, edges: [a]}]\n"), "routes[0].split");
  EXPECT_EQ(KeyOfError("routes: [{id: r, edges: [a]}, {id: r, edges: [b]}]\n"), "routes[1].id");
  EXPECT_EQ(KeyOfError("routes: [7]\n"), "routes[0]");
  EXPECT_EQ(KeyOfError("routes: [{id: r, split: train, edges: [a, b]}]\n"), "accepted");
}

TEST(ReadRouteFile, ReadsTheShippedTown) {
  const std::vector<RouteSpec> routes = ReadRouteFile(std::string(SD_SOURCE_DIR) + "/networks/town01/routes.yaml");
  ASSERT_FALSE(routes.empty());
  for (const RouteSpec& r : routes) {
    EXPECT_FALSE(r.edges.empty()) << r.id;
    EXPECT_TRUE(r.split == "train" || r.split == "test") << r.id;
  }
}

// A street of three junctions, 100 m apart (A0 - B0 - C0, one lane each way): SUMO's
// netgenerate adds turnaround links at the dead ends A0 and C0, the lanes 3.2 m apart.
fs::path StreetNet() {
  const fs::path dir = sd_test::TestTempRootPath() / "street";
  fs::create_directories(dir);
  const fs::path net = dir / "street.net.xml";
  if (!fs::exists(net)) {
    const std::string cmd = "netgenerate --grid --grid.x-number 3 --grid.y-number 1 --grid.length 100 -o " +
                            net.string() + " >" + (dir / "netgenerate.log").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  return net;
}

ExperimentConfig StreetConfig(const std::string& extra) {
  const fs::path dir = StreetNet().parent_path();
  std::ofstream(dir / "routes.yaml") << "routes:\n  - {id: back, split: test, edges: [B0A0, A0B0]}\n"
                                     << "  - {id: through, split: train, edges: [A0B0, B0C0]}\n";
  std::ofstream(dir / "c.yaml") << "scenario:\n  network: street.net.xml\n  routes_file: routes.yaml\n" << extra;
  return LoadExperimentConfig((dir / "c.yaml").string());
}

std::unique_ptr<TrafficSim> StreetSim() {
  TrafficConfig t;
  t.vehicles = t.pedestrians = 0;
  return MakeTrafficSim(StreetNet().string(), t);
}

// The key of PlanRoutes' error for `config` ("accepted" when none).
std::string PlanError(const ExperimentConfig& config, TrafficSim& sim) {
  try {
    PlanRoutes(config, sim);
  } catch (const ConfigError& e) {
    return e.key() + ": " + e.problem();
  }
  return "accepted";
}

TEST(PlanRoutes, GivenUTurnExitsNamingTheRouteAndTheLink) {
  const auto sim = StreetSim();
  const std::string err = PlanError(StreetConfig("  routes: test\n"), *sim);
  EXPECT_NE(err.find("route back (B0A0_0 -> A0B0_0)"), std::string::npos) << err;
  EXPECT_NE(err.find("turnaround"), std::string::npos) << err;
  // Allowed, the 1.6 m turning radius is still too tight for the default sedan (3.9 m).
  const std::string allowed = PlanError(StreetConfig("  routes: test\n  allow_turnarounds: true\n"), *sim);
  EXPECT_NE(allowed.find("1.6 m"), std::string::npos) << allowed;
  EXPECT_EQ(PlanError(StreetConfig("  routes: train\n"), *sim), "accepted");
}

bool HasUTurn(const Route& r) {
  for (std::size_t i = 0; i + 1 < r.edges.size(); ++i)  // B0A0 then A0B0: the same junctions reversed
    if (r.edges[i].substr(0, 2) == r.edges[i + 1].substr(2, 2) &&
        r.edges[i].substr(2, 2) == r.edges[i + 1].substr(0, 2))
      return true;
  return false;
}

TEST(RandomRoutes, SkipsTurnaroundsAndCountsThem) {
  const auto sim = StreetSim();
  RouteCheckTally tally;
  const std::vector<Route> routes = RandomRoutes(*sim, 2, 50, 1000, 1, "s_", RouteCheckOptions{}, &tally);
  ASSERT_EQ(routes.size(), 2u);
  for (const Route& r : routes) EXPECT_FALSE(HasUTurn(r)) << r.name;
  EXPECT_GT(tally.skipped["turnaround"], 0);
  EXPECT_EQ(tally.total(), tally.skipped["turnaround"]);
  EXPECT_GE(tally.checked, tally.total() + 2);
  ASSERT_FALSE(tally.examples.empty());
  EXPECT_NE(tally.examples.front().find("turnaround"), std::string::npos) << tally.examples.front();
}

}  // namespace
}  // namespace sd
