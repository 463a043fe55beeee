// ReadRouteFile on bad routes files: each is a ConfigError naming the file and the key (found
// by fuzzing, tests/fuzz/routes_reader_fuzz.cpp: yaml-cpp's own exceptions escaped).
#include "experiments/route_set.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/config_error.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

std::string WriteRoutes(const std::string& text) {
  const auto file = sd_test::TestTempRootPath() / "routes.yaml";
  std::ofstream(file) << text;
  return file.string();
}

void ExpectRefused(const std::string& text, const std::string& key) {
  const std::string file = WriteRoutes(text);
  try {
    ReadRouteFile(file);
    FAIL() << "accepted: " << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file) << text;
    EXPECT_EQ(e.key(), key) << text;
  }
}

TEST(RouteSet, AGoodFileIsRead) {
  const auto routes = ReadRouteFile(WriteRoutes("routes:\n  - {id: r1, split: train, edges: [A0B0, B0B1]}\n"));
  ASSERT_EQ(routes.size(), 1u);
  EXPECT_EQ(routes[0].id, "r1");
  EXPECT_EQ(routes[0].split, "train");
  EXPECT_EQ(routes[0].edges, (std::vector<std::string>{"A0B0", "B0B1"}));
}

TEST(RouteSet, AScalarOrAListIsNotARoutesFile) {
  ExpectRefused("just text\n", "routes");
  ExpectRefused("- a\n- b\n", "routes");
  ExpectRefused("routes: 3\n", "routes");
}

TEST(RouteSet, RoutesThatAreNotMapsOfNamesAreNamed) {
  ExpectRefused("routes:\n  - r1\n", "routes[0]");
  ExpectRefused("routes:\n  - {id: r1, edges: [A0B0]}\n  - {id: {a: 1}, edges: [A0B0]}\n", "routes[1]");
  ExpectRefused("routes:\n  - {id: r1, edges: [A0B0, [x]]}\n", "routes[0]");
  ExpectRefused("routes:\n  - {id: r1, split: [train], edges: [A0B0]}\n", "routes[0]");
}

}  // namespace
}  // namespace sd
