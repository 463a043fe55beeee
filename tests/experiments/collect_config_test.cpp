// The collect config: the shipped collect.yaml reads into CollectConfig as documented (three
// towns on their train routes, far-side lights for the stop classifier, cameras on, the
// perturbation ranges), and its own keys are checked like every other config key.
#include <gtest/gtest.h>

#include "cli_run.hpp"
#include "core/config_error.hpp"
#include "experiments/collect_command.hpp"

namespace sd {
namespace {

TEST(CollectConfig, ShippedConfigReadsAsDocumented) {
  std::int64_t frames = 0;
  const CollectConfig c = LoadCollectConfig(DefaultCollectConfig(), &frames);
  EXPECT_EQ(frames, 36000);
  ASSERT_EQ(c.towns.size(), 3u);
  EXPECT_EQ(c.towns[0].name, "town01");
  EXPECT_EQ(c.towns[1].name, "town02");
  EXPECT_EQ(c.towns[2].name, "town03");
  for (const CollectTown& t : c.towns) {
    EXPECT_TRUE(t.env.cameras.enabled);
    EXPECT_EQ(t.env.cameras.lights, LightPlacement::FarSide) << "the front camera must see the red head";
    EXPECT_EQ(t.env.cameras.every_ticks, 1);
    EXPECT_EQ(t.env.cameras.rig.cameras.size(), 3u);
    EXPECT_NE(t.env.net_file.find(t.name + ".net.xml"), std::string::npos);
    EXPECT_TRUE(static_cast<bool>(t.plan_routes));
  }
  EXPECT_FALSE(c.autopilot.perturbation.enabled) << "the collector's perturbation replaces the autopilot's";
  EXPECT_TRUE(c.perturbation.enabled);
  EXPECT_DOUBLE_EQ(c.perturbation.steer_min, 0.1);
  EXPECT_DOUBLE_EQ(c.perturbation.steer_max, 0.4);
  EXPECT_DOUBLE_EQ(c.perturbation.duration_max, 2.0);
  EXPECT_EQ(c.validation_every, 10);
  EXPECT_EQ(c.vehicles[1], 100);
  EXPECT_GE(c.weather_presets.size(), 10u);
  EXPECT_FALSE(c.config_text.empty());
}

// The online-perception config: the policies' 96 px geometry, the demo's fixed traffic, no
// perturbation, every frame evaluated; with a policy driving, its checkpoint's geometry.
TEST(CollectConfig, OnlineConfigDrivesUnperturbedAtThePolicysGeometry) {
  std::int64_t frames = 0;
  const std::string file = std::string(SD_SOURCE_DIR) + "/experiments/configs/collect_online.yaml";
  const CollectConfig c = LoadCollectConfig(file, &frames);
  EXPECT_EQ(frames, 3000);
  ASSERT_EQ(c.towns.size(), 3u);
  EXPECT_EQ(c.towns[0].env.bev.width, 96);
  EXPECT_FALSE(c.perturbation.enabled);
  EXPECT_EQ(c.validation_every, 0);
  EXPECT_EQ(c.vehicles[0], 60);
  EXPECT_EQ(c.vehicles[1], 60);
  EXPECT_EQ(c.driver, nullptr);
  const CollectConfig p =
      LoadCollectConfig(file, &frames, "ppo:" + std::string(SD_SOURCE_DIR) + "/experiments/models/agent_ppo.pt");
  EXPECT_NE(p.driver, nullptr);
  EXPECT_NE(p.config_text, c.config_text) << "the driver is part of the resume check";
  EXPECT_DOUBLE_EQ(p.towns[0].env.bev.pixels_per_meter, 2.5);
}

TEST(CollectConfig, BadKeysNameTheKey) {
  const auto dir = sd_test::TempDir("collect_config");
  auto key_of = [&](const std::string& text) {
    const auto f = sd_test::Write(dir / "c.yaml", text);
    try {
      LoadCollectConfig(f.string(), nullptr);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key_of("collect: {towns: [town09]}\n"), "collect.towns");
  EXPECT_EQ(key_of("collect: {vehicles: [50, 10]}\n"), "collect.vehicles");
  EXPECT_EQ(key_of("collect: {weather_presets: [Sunny]}\n"), "collect.weather_presets");
  EXPECT_EQ(key_of("collect: {jpeg_quality: 0}\n"), "collect.jpeg_quality");
  EXPECT_EQ(key_of("collect: {perturbation: {duration: [1]}}\n"), "collect.perturbation.duration");
  EXPECT_EQ(key_of("autopilot: {perturbation: {probability: 0.1}}\n"), "autopilot.perturbation");
  EXPECT_EQ(key_of("collect: {town: [town01]}\n"), "collect.town");
  EXPECT_EQ(key_of("collect: {towns: [town02], seed: 3}\n"), "(accepted)");
}

}  // namespace
}  // namespace sd
