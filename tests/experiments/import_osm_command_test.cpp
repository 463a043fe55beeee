// `sumodrive import-osm` end to end on a small OpenStreetMap extract the test writes (a 3 x 3
// grid of streets about 150 m apart near Munich, its centre node a traffic signal): the town
// it makes has guessed sidewalks, crossings and the light, a UTM projection, train/test
// routes, passes the smoke batch, and `batch` drives it.
#include "experiments/import_osm_command.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "tests/test_networks.hpp"

namespace {
namespace fs = std::filesystem;

using sd_test::RunResult;
using sd_test::Sumodrive;
using sd_test::TempDir;
using sd_test::Write;

fs::path WriteGridOsm(const fs::path& file) {
  std::string osm = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<osm version=\"0.6\" generator=\"sumodrive-test\">\n";
  char buf[200];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      std::snprintf(buf, sizeof buf, "  <node id=\"%d\" version=\"1\" lat=\"%.7f\" lon=\"%.7f\">", 1 + 3 * i + j,
                    48.13 + i * 0.00135, 11.55 + j * 0.002);
      osm += buf;
      osm += (i == 1 && j == 1) ? "<tag k=\"highway\" v=\"traffic_signals\"/></node>\n" : "</node>\n";
    }
  for (int k = 0; k < 6; ++k) {  // rows 0..2, then columns 0..2
    osm += "  <way id=\"" + std::to_string(100 + k) + "\" version=\"1\">";
    for (int m = 0; m < 3; ++m)
      osm += "<nd ref=\"" + std::to_string(k < 3 ? 1 + 3 * k + m : 1 + 3 * m + k - 3) + "\"/>";
    osm += std::string("<tag k=\"highway\" v=\"") + (k < 3 ? "residential" : "secondary") + "\"/></way>\n";
  }
  return Write(file, osm + "</osm>\n");
}

TEST(ImportOsm, ExtractBecomesATownThatBatchDrives) {
  const fs::path d = TempDir("import_osm");
  const fs::path osm = WriteGridOsm(d / "grid.osm");
  const fs::path town = d / "networks" / "tinytown";
  const RunResult r = Sumodrive("import-osm " + osm.string() + " --out " + town.string() +
                                " --train-routes 2 --test-routes 1 --min-length 100 --max-length 800");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("smoke batch: route tinytown_test_00"), std::string::npos) << r.output;
  const std::string net = sd_test::ReadText(town / "tinytown.net.xml");
  EXPECT_NE(net.find("<tlLogic"), std::string::npos);               // the traffic_signals node
  EXPECT_NE(net.find("function=\"crossing\""), std::string::npos);  // crossings guessed
  EXPECT_NE(net.find("allow=\"pedestrian\""), std::string::npos);   // sidewalks guessed
  EXPECT_NE(net.find("+proj=utm +zone=32"), std::string::npos);     // UTM projection
  const std::string routes = sd_test::ReadText(town / "routes.yaml");
  EXPECT_NE(routes.find("id: tinytown_train_00"), std::string::npos) << routes;
  EXPECT_NE(routes.find("id: tinytown_test_00"), std::string::npos) << routes;

  const fs::path cfg = Write(d / "c.yaml", "network: " + (town / "tinytown.net.xml").string() +
                                               "\nroutes: all\ntraffic: {vehicles: 4, pedestrians: 4}\n");
  const RunResult b = Sumodrive("batch --quiet --config " + cfg.string() + " --out " + (d / "out").string());
  ASSERT_EQ(b.status, 0) << b.output;
  std::ifstream in(d / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["episodes"].size(), 3u);
  for (const auto& e : s["episodes"]) EXPECT_GT(e["route_completion"].get<double>(), 0.5) << e.dump();
}

TEST(ImportOsm, BadExtractOrTakenFolderExitsTwoNamingIt) {
  const fs::path d = TempDir("import_osm_bad");
  const fs::path bad = Write(d / "bad.osm", "<osm version=\"0.6\"><node id=\"1\" lat=\"48\" lon=\"11\"/></osm>\n");
  const RunResult r = Sumodrive("import-osm " + bad.string() + " --out " + (d / "t1").string() + " --no-smoke");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string()), std::string::npos) << r.output;
  fs::create_directories(d / "t2");
  Write(d / "t2" / "keep.txt", "x");
  const RunResult taken =
      Sumodrive("import-osm " + WriteGridOsm(d / "g.osm").string() + " --out " + (d / "t2").string());
  EXPECT_EQ(taken.status, 2) << taken.output;
  EXPECT_NE(taken.output.find("--out"), std::string::npos) << taken.output;
}

TEST(ImportOsm, NetconvertGetsTheOptionsOfADrivingStudy) {
  const std::vector<std::string> args = sd::NetconvertOsmArgs("x.osm", "x.net.xml");
  for (const char* option :
       {"--sidewalks.guess", "--crossings.guess", "--tls.guess-signals", "--tls.join", "--ramps.guess",
        "--junctions.join", "--geometry.remove", "--proj.utm", "--no-turnarounds"})
    EXPECT_NE(std::find(args.begin(), args.end(), option), args.end()) << option;
}

}  // namespace
