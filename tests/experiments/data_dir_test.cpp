// Where the program finds its towns, configs and models: $SUMODRIVE_DATA_DIR, else the
// installed share folder next to the program, else the source tree.
#include "experiments/data_dir.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "experiments/experiment_config.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;
using sd_test::Shell;
using sd_test::TempDir;
using sd_test::Write;

TEST(DataDir, TheEnvironmentOverridesTheSourceTree) {
  unsetenv("SUMODRIVE_DATA_DIR");
  EXPECT_EQ(DataDir(), SD_SOURCE_DIR);  // the test binary is not installed
  EXPECT_EQ(DataPath("networks"), std::string(SD_SOURCE_DIR) + "/networks");
  setenv("SUMODRIVE_DATA_DIR", "/opt/sd-data", 1);
  EXPECT_EQ(DataDir(), "/opt/sd-data");
  EXPECT_EQ(NetworksDir(), "/opt/sd-data/networks");
  unsetenv("SUMODRIVE_DATA_DIR");
}

// cmake --install into a fresh prefix; the installed program runs a batch from another folder
// on the installed town.
TEST(DataDir, AnInstalledProgramFindsItsData) {
  const fs::path d = TempDir("install");
  const fs::path prefix = d / "prefix", elsewhere = d / "elsewhere";
  auto r = Shell(std::string(SD_CMAKE_COMMAND) + " --install " + SD_BINARY_DIR + " --prefix " + prefix.string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(prefix / "share/sumodrive/networks/town01/town01.net.xml"));
  ASSERT_TRUE(fs::exists(prefix / "share/sumodrive/experiments/models/agent_ppo.pt"));
  fs::create_directories(elsewhere);
  Write(elsewhere / "c.yaml",
        "scenario: {network: town01, routes: [town01_test_00]}\ntraffic: {vehicles: 5, pedestrians: 5}\n");
  r = Shell("cd " + elsewhere.string() + " && env -u SUMODRIVE_DATA_DIR -u SUMODRIVE_NETWORKS " +
            (prefix / "bin/sumodrive").string() + " batch --quiet --config c.yaml --out out");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(elsewhere / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_NE(s.dump().find((prefix / "share/sumodrive/networks/town01").string()), std::string::npos)
      << "the batch did not drive the installed town";
}

}  // namespace
}  // namespace sd
