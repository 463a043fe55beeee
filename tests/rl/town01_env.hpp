// Town01 for the env tests of tests/rl: its network file, a fixed five-edge loop route (a fixed
// route keeps the tests independent of routes.yaml) and the env config the driving tests share
// (libsumo, 30 vehicles, 30 pedestrians). Each test builds its own env from it: libsumo allows
// one simulation per process at a time, so a test's env must be destroyed before the next one.
#pragma once

#include <string>
#include <vector>

#include "rl/driving_env.hpp"

namespace sd::test {

inline const std::string kTown01Net = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";
// town01_test_00's edges would do as well.
inline const std::vector<std::string> kTown01Loop = {"A0B0", "B0B1", "B1B2", "B2A2", "A2A1"};

inline EnvConfig Town01Config() {
  EnvConfig c;
  c.net_file = kTown01Net;
  c.traffic.vehicles = 30;
  c.traffic.pedestrians = 30;
  return c;
}

}  // namespace sd::test
