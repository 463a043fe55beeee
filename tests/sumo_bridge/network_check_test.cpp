// The network check on nets a test makes with netconvert and then edits (tests/test_networks.hpp):
// what SUMO 1.15 cannot load or run is found and named, and the patched copy is clean and
// loads in SUMO.
#include "sumo_bridge/network_check.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/config_error.hpp"
#include "sumo_bridge/town_loader.hpp"
#include "tests/temp_dir.hpp"
#include "tests/test_networks.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;

bool Mentions(const NetworkCheck& check, const std::string& where, const std::string& text) {
  for (const NetworkProblem& p : check.problems)
    if (p.where == where && p.problem.find(text) != std::string::npos) return true;
  return false;
}

TEST(NetworkCheck, KnowsSumo115ClassesOnly) {
  for (const char* c : {"passenger", "pedestrian", "rail_fast", "custom2", "all", "public_transport"})
    EXPECT_TRUE(IsSumo115VehicleClass(c)) << c;
  for (const char* c : {"scooter", "subway", "cable_car", "aircraft", "wheelchair", "container", "drone", ""})
    EXPECT_FALSE(IsSumo115VehicleClass(c)) << c;
}

TEST(NetworkCheck, NetconvertNetIsClean) {
  const fs::path d = sd_test::TestTempDir("netcheck_clean");
  const NetworkCheck check = CheckNetwork(sd_test::WriteLNet(d, "l").string());
  EXPECT_TRUE(check.problems.empty()) << check.problems.front().where;
  EXPECT_FALSE(check.version.empty());
  EXPECT_FALSE(check.newer_format);  // netconvert 1.15 wrote it
}

TEST(NetworkCheck, NamesAnUnknownClassAndAMultiLaneBidiEdge) {
  const fs::path d = sd_test::TestTempDir("netcheck_bad");
  const fs::path net = sd_test::WriteLNet(d, "l");
  sd_test::AddUnknownClass(net);
  sd_test::AddMultiLaneBidi(net);
  const NetworkCheck check = CheckNetwork(net.string());
  ASSERT_EQ(check.problems.size(), 3u);
  EXPECT_TRUE(Mentions(check, "lane 'bc_0'", "vehicle class 'scooter' in disallow"));
  EXPECT_TRUE(Mentions(check, "edge 'ab'", "bidi"));
  EXPECT_TRUE(Mentions(check, "edge 'ba'", "bidi"));
}

TEST(NetworkCheck, NewerNetVersionIsNoticed) {
  const fs::path d = sd_test::TestTempDir("netcheck_version");
  const fs::path net = sd_test::WriteLNet(d, "l");
  sd_test::EditNet(net, "<net version=\"1.9\"", "<net version=\"1.20\"");
  const NetworkCheck check = CheckNetwork(net.string());
  EXPECT_EQ(check.version, "1.20");
  EXPECT_TRUE(check.newer_format);
}

TEST(NetworkCheck, FixedCopyIsCleanKeepsTheRestAndLoadsInSumo) {
  const fs::path d = sd_test::TestTempDir("netcheck_fix");
  const fs::path net = sd_test::WriteLNet(d, "l");
  sd_test::AddUnknownClass(net);
  sd_test::AddMultiLaneBidi(net);
  const fs::path fixed = d / "fixed.net.xml";
  const std::vector<std::string> changes = FixNetwork(net.string(), fixed.string());
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_NE(changes[0].find("lane 'bc_0'"), std::string::npos) << changes[0];
  EXPECT_TRUE(CheckNetwork(fixed.string()).problems.empty());
  const std::string text = sd_test::ReadText(fixed);
  EXPECT_EQ(text.find("scooter"), std::string::npos);
  EXPECT_EQ(text.find("bidi="), std::string::npos);
  EXPECT_EQ(LoadTown(fixed.string())->map.edges.size(), LoadTown(net.string())->map.edges.size());
  const std::string sumo =
      "sumo --xml-validation never --no-step-log true -n " + fixed.string() + " --end 1 >/dev/null 2>&1";
  EXPECT_EQ(std::system(sumo.c_str()), 0);
  const std::string refused =
      "sumo --xml-validation never --no-step-log true -n " + net.string() + " --end 1 >/dev/null 2>&1";
  EXPECT_NE(std::system(refused.c_str()), 0);  // what the check saves users from
}

TEST(NetworkCheck, AllowOfUnknownClassesOnlyClosesTheLane) {
  const fs::path d = sd_test::TestTempDir("netcheck_allow");
  const fs::path net = sd_test::WriteLNet(d, "l");
  sd_test::EditNet(net, "<lane id=\"cd_0\" ", "<lane id=\"cd_0\" allow=\"drone scooter\" ");
  const fs::path fixed = d / "fixed.net.xml";
  ASSERT_EQ(FixNetwork(net.string(), fixed.string()).size(), 2u);
  const std::string text = sd_test::ReadText(fixed);
  const auto at = text.find("<lane id=\"cd_0\"");
  ASSERT_NE(at, std::string::npos);
  const std::string lane = text.substr(at, text.find('>', at) - at);
  EXPECT_NE(lane.find("disallow=\"all\""), std::string::npos) << lane;
  EXPECT_EQ(lane.find(" allow="), std::string::npos) << lane;
}

TEST(NetworkCheck, MissingOrGarbledNetIsAConfigErrorNamingIt) {
  const fs::path d = sd_test::TestTempDir("netcheck_garbled");
  sd_test::WriteText(d / "bad.net.xml", "<net><edge");
  for (const fs::path& f : {d / "absent.net.xml", d / "bad.net.xml"}) {
    try {
      CheckNetwork(f.string());
      ADD_FAILURE() << f;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), f.string());
    }
  }
}

}  // namespace
}  // namespace sd
