// The cameras: and weather: config sections: keys land in CameraConfig / WeatherConfig,
// angles in *_deg keys, bad values and unknown keys named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/config_error.hpp"
#include "experiments/experiment_config.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {
namespace fs = std::filesystem;

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path dir = sd_test::TestTempRootPath() / "camera_config";
  fs::create_directories(dir);
  const fs::path f = dir / name;
  std::ofstream(f) << text;
  return f;
}

TEST(CameraConfigYaml, KeysLandInTheirStructs) {
  const fs::path f = Write("cams.yaml",
                           "cameras:\n"
                           "  detail: low\n"
                           "  lights: far_side\n"
                           "  depth: true\n"
                           "  every_ticks: 2\n"
                           "  rig:\n"
                           "    front: {yaw_deg: 0, fov_deg: 90, width: 256, height: 128, z: 1.5}\n"
                           "    back: {yaw_deg: 180, pitch_deg: -10, width: 256, height: 128}\n"
                           "weather: {preset: HardRainNoon, dynamic: true, speed: 2}\n");
  const ExperimentConfig c = LoadExperimentConfig(f.string());
  const CameraConfig& cam = c.env.cameras;
  EXPECT_TRUE(cam.enabled);
  EXPECT_EQ(cam.detail, DetailLevel::Low);
  EXPECT_EQ(cam.lights, LightPlacement::FarSide);
  EXPECT_TRUE(cam.depth);
  EXPECT_FALSE(cam.semantic);
  EXPECT_EQ(cam.every_ticks, 2);
  ASSERT_EQ(cam.rig.cameras.size(), 2u);
  EXPECT_EQ(cam.rig.cameras[0].name, "front");
  EXPECT_NEAR(cam.rig.cameras[0].fov, kPi / 2, 1e-12);
  EXPECT_EQ(cam.rig.cameras[0].width, 256);
  EXPECT_NEAR(cam.rig.cameras[0].z, 1.5, 1e-12);
  EXPECT_NEAR(cam.rig.cameras[1].yaw, kPi, 1e-12);
  EXPECT_NEAR(cam.rig.cameras[1].pitch, -10 * kPi / 180, 1e-12);
  EXPECT_EQ(c.env.weather.preset, "HardRainNoon");
  EXPECT_TRUE(c.env.weather.dynamic);
  EXPECT_EQ(c.env.weather.speed, 2);
}

TEST(CameraConfigYaml, DefaultsAreSpecRigAndOff) {
  const ExperimentConfig c = LoadExperimentConfig(Write("none.yaml", "seeds: [0]\n").string());
  EXPECT_FALSE(c.env.cameras.enabled);
  ASSERT_EQ(c.env.cameras.rig.cameras.size(), 3u);
  EXPECT_EQ(c.env.weather.preset, "ClearNoon");
  const ExperimentConfig d = LoadExperimentConfig(Write("on.yaml", "cameras: {enabled: true}\n").string());
  EXPECT_TRUE(d.env.cameras.enabled);
}

TEST(CameraConfigYaml, BadValuesAreNamed) {
  auto key_of = [](const std::string& text) {
    try {
      LoadExperimentConfig(Write("bad.yaml", text).string());
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(key_of("cameras: {detail: ultra}\n"), "cameras.detail");
  EXPECT_EQ(key_of("cameras: {lights: middle}\n"), "cameras.lights");
  EXPECT_EQ(key_of("cameras: {every_ticks: 0}\n"), "cameras.every_ticks");
  EXPECT_EQ(key_of("cameras: {rig: {front: {fov_deg: 200}}}\n"), "cameras.rig.front.fov_deg");
  EXPECT_EQ(key_of("cameras: {rig: {front: {fov: 100}}}\n"), "cameras.rig.front.fov");  // unknown key
  EXPECT_EQ(key_of("weather: {preset: Sunny}\n"), "weather.preset");
}

// The ConfigError a config gives ("(no error)" when it loads).
ConfigError ErrorOf(const std::string& text) {
  try {
    LoadExperimentConfig(Write("range.yaml", text).string());
  } catch (const ConfigError& e) {
    return e;
  }
  return ConfigError("", "(no error)", "");
}

// Every number of the two sections is finite and in its documented range; the message names
// the key and gives the range with its unit.
TEST(CameraConfigYaml, NumbersOutOfRangeOrNotFiniteAreRefusedWithTheUnit) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"cameras: {draw_distance: .nan}\n", "cameras.draw_distance"},
      {"cameras: {draw_distance: 5000}\n", "cameras.draw_distance"},
      {"cameras: {detail_distance: .inf}\n", "cameras.detail_distance"},
      {"cameras: {near_plane: .nan}\n", "cameras.near_plane"},
      {"cameras: {every_ticks: 100000}\n", "cameras.every_ticks"},
      {"cameras: {rig: {front: {x: .nan}}}\n", "cameras.rig.front.x"},
      {"cameras: {rig: {front: {y: 1e9}}}\n", "cameras.rig.front.y"},
      {"cameras: {rig: {front: {z: -1}}}\n", "cameras.rig.front.z"},
      {"cameras: {rig: {front: {yaw_deg: .inf}}}\n", "cameras.rig.front.yaw_deg"},
      {"cameras: {rig: {front: {pitch_deg: 120}}}\n", "cameras.rig.front.pitch_deg"},
      {"cameras: {rig: {front: {fov_deg: .nan}}}\n", "cameras.rig.front.fov_deg"},
      {"cameras: {rig: {front: {width: 5000, height: 5000}}}\n", "cameras.rig.front.width"},
      {"cameras: {rig: {front: {height: 4}}}\n", "cameras.rig.front.height"},
      {"weather: {speed: .nan}\n", "weather.speed"},
      {"weather: {speed: -1}\n", "weather.speed"},
  };
  for (const auto& [yaml, key] : cases) {
    const ConfigError e = ErrorOf(yaml);
    EXPECT_EQ(e.key(), key) << yaml;
    EXPECT_NE(e.file().find("range.yaml"), std::string::npos) << yaml;
    EXPECT_NE(e.problem().find("expected a number in"), std::string::npos) << yaml << e.problem();
  }
  EXPECT_NE(ErrorOf("cameras: {draw_distance: .nan}\n").problem().find("2000] m, got nan"), std::string::npos);
  EXPECT_NE(ErrorOf("cameras: {rig: {front: {pitch_deg: 120}}}\n").problem().find("90] deg"), std::string::npos);
  EXPECT_NE(ErrorOf("cameras: {every_ticks: 100000}\n").problem().find("ticks"), std::string::npos);
  EXPECT_NE(ErrorOf("cameras: {rig: {front: {height: 4}}}\n").problem().find("px"), std::string::npos);
}

// The ends of each range are accepted (the checks refuse only what is outside).
TEST(CameraConfigYaml, RangeEndsAreAccepted) {
  const ConfigError e = ErrorOf(
      "cameras:\n"
      "  every_ticks: 1000\n"
      "  draw_distance: 2000\n"
      "  detail_distance: 0\n"
      "  near_plane: 4.99\n"
      "  rig:\n"
      "    a: {x: -20, y: 20, z: 0, yaw_deg: -360, pitch_deg: 90, fov_deg: 179, width: 4096, height: 8}\n"
      "weather: {speed: 1000}\n");
  EXPECT_EQ(e.key(), "(no error)") << e.what();
}

}  // namespace
}  // namespace sd
