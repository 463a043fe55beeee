// Fastest routes on our own map (sumo_bridge/map_router.hpp): as fast as SUMO's own router's on
// town01, connected (SUMO inserts a car on each), and empty where no route exists.
#include "sumo_bridge/map_router.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <string>

#include "sumo_bridge/sumo_sim.hpp"

namespace sd {
namespace {

const std::string kTown01 = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";

// s to drive `ids` at each edge's fastest drivable lane's limit.
double Seconds(const RoadMap& map, const std::vector<std::string>& ids) {
  double s = 0;
  for (const std::string& id : ids) {
    const Edge& e = map.edges[map.FindEdge(id)];
    double v = 0;
    for (int l : e.lanes)
      if (map.lanes[l].drivable) v = std::max(v, map.lanes[l].speed_limit);
    s += e.length / v;
  }
  return s;
}

TEST(MapRouter, IsAsFastAsSumosRouterAndSumoDrivesIt) {
  TrafficConfig config;
  config.net_crop = "off";  // FindRoute is SUMO's
  auto sim = MakeTrafficSim(kTown01, config);
  const RoadMap& map = sim->map();
  const MapRouter router(map);
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"A0B0", "D2C2"}, {"B1A1", "E0E1"}, {"A0B0", "A1A0"}, {"C2C1", "B0A0"}, {"D1E1", "A2B2"}};
  int k = 0;
  for (const auto& [from, to] : pairs) {
    const std::vector<std::string> sumo = sim->FindRoute(from, to), ours = router.Route(from, to);
    ASSERT_FALSE(sumo.empty()) << from << " -> " << to;
    ASSERT_FALSE(ours.empty()) << from << " -> " << to;
    EXPECT_EQ(ours.front(), from);
    EXPECT_EQ(ours.back(), to);
    EXPECT_LE(Seconds(map, ours), Seconds(map, sumo) + 1e-6) << from << " -> " << to;
    const std::string id = "mr" + std::to_string(k++);
    libsumo::Route::add(id + "_r", ours);
    EXPECT_NO_THROW(libsumo::Vehicle::add(id, id + "_r")) << from << " -> " << to << ": SUMO finds it disconnected";
  }
  EXPECT_EQ(router.Route("A0B0", "A0B0"), std::vector<std::string>{"A0B0"});
  EXPECT_TRUE(router.Route("A0B0", "no_such_edge").empty());
  EXPECT_TRUE(router.Route(":A0_0", "A0B0").empty()) << "internal edges are not route ends";
}

}  // namespace
}  // namespace sd
