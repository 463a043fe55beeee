// Nets SUMO 1.15 cannot run, made by the test (tests/test_networks.hpp): `batch` exits 2
// naming the net and the edge or class; with `scenario.network_fixes: true` it drives a
// patched copy written beside the run and lists the changes (stderr, summary.json).
#include "experiments/network_fixes.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "tests/test_networks.hpp"

namespace {
namespace fs = std::filesystem;

using sd_test::RunResult;
using sd_test::Sumodrive;
using sd_test::TempDir;
using sd_test::Write;

// A config on `net` with one short random route and light traffic.
fs::path ConfigOn(const fs::path& dir, const fs::path& net, bool fixes) {
  return Write(dir / "c.yaml", "scenario:\n  network: " + net.filename().string() +
                                   "\n  network_fixes: " + (fixes ? "true" : "false") +
                                   "\n  random_routes: {count: 1, min_length: 150, max_length: 400, seed: 1}\n"
                                   "traffic: {vehicles: 2, pedestrians: 0}\nseeds: [0]\n");
}

struct BrokenNet {
  const char* name;
  std::function<void(const fs::path&)> edit;
  const char* named;  // what the error names
};

const BrokenNet kBroken[] = {
    {"unknown_class", sd_test::AddUnknownClass, "scooter"},
    {"multi_lane_bidi", sd_test::AddMultiLaneBidi, "edge 'ab'"},
};

TEST(NetworkFixes, NetSumoCannotRunExitsTwoNamingFileAndEdgeOrClass) {
  for (const BrokenNet& b : kBroken) {
    const fs::path d = TempDir(std::string("netfix_refused_") + b.name);
    const fs::path net = sd_test::WriteLNet(d, b.name);
    b.edit(net);
    const RunResult r =
        Sumodrive("batch --config " + ConfigOn(d, net, false).string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(fs::weakly_canonical(net).string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(b.named), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("network_fixes: true"), std::string::npos) << r.output;  // the fix
    EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
  }
}

TEST(NetworkFixes, WithNetworkFixesBothNetsDriveAPatchedCopy) {
  for (const BrokenNet& b : kBroken) {
    const fs::path d = TempDir(std::string("netfix_driven_") + b.name);
    const fs::path net = sd_test::WriteLNet(d, b.name);
    b.edit(net);
    const RunResult r =
        Sumodrive("batch --config " + ConfigOn(d, net, true).string() + " --out " + (d / "out").string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("network_fixes"), std::string::npos) << r.output;  // what changed, on stderr
    std::ifstream in(d / "out" / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    ASSERT_EQ(s["episodes"].size(), 1u);
    EXPECT_GT(s["episodes"][0]["route_completion"].get<double>(), 0.5) << s["episodes"][0].dump();
    ASSERT_TRUE(s.contains("network_fixes")) << s.dump();
    EXPECT_FALSE(s["network_fixes"]["changes"].empty());
    EXPECT_EQ(s["network_fixes"]["original"], fs::weakly_canonical(net).string());
    const fs::path patched = s["network_fixes"]["patched"].get<std::string>();
    EXPECT_EQ(patched.parent_path(), d / "out");
    const std::string text = sd_test::ReadText(patched);
    EXPECT_EQ(text.find("scooter"), std::string::npos);
    EXPECT_EQ(text.find("bidi="), std::string::npos);
  }
}

TEST(NetworkFixes, CleanNetIsDrivenAsGiven) {
  const fs::path d = TempDir("netfix_clean");
  const fs::path net = sd_test::WriteLNet(d, "clean");
  const RunResult r = Sumodrive("batch --config " + ConfigOn(d, net, true).string() + " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(d / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_FALSE(s.contains("network_fixes"));
  EXPECT_EQ(s["network"], fs::weakly_canonical(net).string());
}

}  // namespace
