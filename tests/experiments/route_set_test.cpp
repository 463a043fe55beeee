// The routes-file reader: every malformed file is a ConfigError naming the file and the
// route's key, never a raw yaml-cpp conversion error (the fuzz target
// tests/fuzz/routes_reader_fuzz.cpp found such escapes).
#include "experiments/route_set.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config_error.hpp"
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

}  // namespace
}  // namespace sd
