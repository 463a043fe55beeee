// YamlReader on configs whose keys are not names (a list, a map or ~ as a key): a ConfigError
// naming the file and where, not yaml-cpp's bad conversion (found by
// tests/fuzz/config_reader_fuzz.cpp).
#include "experiments/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/config_error.hpp"
#include "experiments/experiment_config.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

std::string WriteConfig(const std::string& text) {
  const auto file = sd_test::TestTempRootPath() / "keys.yaml";
  std::ofstream(file) << text;
  return file.string();
}

TEST(YamlReader, KeysThatAreNotNamesAreAConfigErrorNamingWhere) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"network: town01\n? [a, b]\n: 3\n", "(top level)"},
      {"network: town01\ntraffic: {~: 3}\n", "traffic"},
      {"network: town01\nppo:\n  eval: {routes: test, ? {x: 1} : 2}\n", "ppo.eval"},
  };
  for (const auto& [text, where] : cases) {
    const std::string file = WriteConfig(text);
    try {
      LoadExperimentConfig(file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), file) << text;
      EXPECT_EQ(e.key(), where) << text;
    }
  }
}

TEST(YamlReader, KeysOfASectionAreItsNames) {
  YamlReader y(WriteConfig("traffic: {vehicles: 3, pedestrians: 4}\n"));
  EXPECT_EQ(y.Keys("traffic"), (std::vector<std::string>{"vehicles", "pedestrians"}));
  // A key that is not a name is refused when the file is read (or, at the latest, by Keys).
  const std::string bad = WriteConfig("traffic: {[1]: 3}\n");
  try {
    YamlReader y2(bad);
    y2.Keys("traffic");
    FAIL() << "a list as a key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "traffic");
  }
}

}  // namespace
}  // namespace sd
