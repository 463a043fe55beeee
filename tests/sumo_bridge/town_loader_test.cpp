// LoadTown: a network is read and indexed once while anyone holds it, and every backend on it
// shares that one read-only model.
#include "sumo_bridge/town_loader.hpp"

#include <gtest/gtest.h>

#include "core/config_error.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {
namespace {

const std::string kTown02 = std::string(SD_SOURCE_DIR) + "/networks/town02/town02.net.xml";

TEST(TownLoader, ANetIsReadOnceWhileItIsHeld) {
  const long before = TownReads();
  auto a = LoadTown(kTown02);
  EXPECT_EQ(TownReads(), before + 1);
  auto b = LoadTown(std::string(SD_SOURCE_DIR) + "/networks/town02/../town02/town02.net.xml");  // same file
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(TownReads(), before + 1);
  EXPECT_FALSE(a->map.lanes.empty());
  a.reset();
  b.reset();
  auto c = LoadTown(kTown02);  // nobody held it: read again
  EXPECT_EQ(TownReads(), before + 2);
}

TEST(TownLoader, BackendsOnOneNetShareItsModel) {
  TrafficConfig c;
  c.backend = "libtraci";
  auto first = MakeTrafficSim(kTown02, c);
  const long reads = TownReads();
  auto second = MakeTrafficSim(kTown02, c);
  EXPECT_EQ(TownReads(), reads) << "the second backend read the net again";
  EXPECT_EQ(first->town().get(), second->town().get());
  EXPECT_EQ(&first->map(), &second->map());
}

TEST(TownLoader, AMissingNetIsAConfigError) { EXPECT_THROW(LoadTown("/nonexistent/none.net.xml"), ConfigError); }

}  // namespace
}  // namespace sd
