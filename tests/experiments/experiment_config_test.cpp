// Config assembly: YAML keys land in the owning structs, degrees only in *_deg keys,
// relative paths against the config's folder, unknown keys rejected by name.
#include "experiments/experiment_config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "core/config_error.hpp"
#include "experiments/yaml_reader.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {
namespace fs = std::filesystem;

fs::path WriteConfig(const std::string& name, const std::string& text) {
  const fs::path dir = sd_test::TestTempRootPath() / "config";
  fs::create_directories(dir);
  const fs::path f = dir / name;
  std::ofstream(f) << text;
  return f;
}

TEST(ExperimentConfig, KeysLandInTheirStructs) {
  const fs::path f = WriteConfig("full.yaml",
                                 "name: study\n"
                                 "scenario: {network: town02, routes: [a, b]}\n"
                                 "traffic: {vehicles: 7, pedestrians: 9, signal_mode: scaled, cycle_scale: 1.5}\n"
                                 "ego: {mass: 1200, max_steer_deg: 30}\n"
                                 "sensors: {gnss_position_std: 0.5}\n"
                                 "autopilot: {time_gap: 2.0, perturbation: {probability: 0.05, steer: [0.2, 0.3]}}\n"
                                 "observation: {road: 'off', stop_zone: gt_binary}\n"
                                 "seeds: [3, 4]\n"
                                 "expect: {driving_score: {min: 0.5}}\n");
  const ExperimentConfig c = LoadExperimentConfig(f.string());
  EXPECT_EQ(c.name, "study");
  EXPECT_NE(c.network.find("networks/town02/town02.net.xml"), std::string::npos);
  EXPECT_EQ(c.routes.ids, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(c.env.traffic.vehicles, 7);
  EXPECT_EQ(c.env.traffic.pedestrians, 9);
  EXPECT_EQ(c.env.traffic.signal_mode, "scaled");
  EXPECT_DOUBLE_EQ(c.env.traffic.cycle_scale, 1.5);
  EXPECT_DOUBLE_EQ(c.env.vehicle.mass, 1200);
  EXPECT_NEAR(c.env.vehicle.max_steer, 30 * kPi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(c.env.noise.gnss_position_std, 0.5);
  EXPECT_DOUBLE_EQ(c.autopilot.time_gap, 2.0);
  EXPECT_TRUE(c.autopilot.perturbation.enabled);  // on with its section
  EXPECT_DOUBLE_EQ(c.autopilot.perturbation.probability, 0.05);
  EXPECT_DOUBLE_EQ(c.autopilot.perturbation.steer_max, 0.3);
  EXPECT_EQ(c.env.observation.sources.at(ChannelKey::Road), SourceKind::Off);
  EXPECT_EQ(c.env.observation.sources.at(ChannelKey::StopZone), SourceKind::GtBinary);
  EXPECT_EQ(c.seeds, (std::vector<int>{3, 4}));
  ASSERT_EQ(c.expect.size(), 1u);
  EXPECT_TRUE(c.expect[0].has_min);
  EXPECT_FALSE(c.expect[0].has_max);
}

TEST(ExperimentConfig, DefaultsAreTheDocumentedOnes) {
  const ExperimentConfig c = LoadExperimentConfig(WriteConfig("empty.yaml", "network: town01\n").string());
  EXPECT_EQ(c.routes.split, "test");
  EXPECT_EQ(c.env.traffic.backend, "libsumo");
  EXPECT_EQ(c.env.traffic.signal_mode, "sumo");
  EXPECT_DOUBLE_EQ(c.env.traffic.spawn_radius, 1000);
  EXPECT_DOUBLE_EQ(c.env.dt, 0.1);
  EXPECT_EQ(c.seeds, std::vector<int>{0});
}

TEST(ExperimentConfig, SpawnRadiusLandsInTheTrafficConfig) {
  const fs::path f = WriteConfig("spawn.yaml", "network: town01\ntraffic: {spawn_radius: 300}\n");
  EXPECT_DOUBLE_EQ(LoadExperimentConfig(f.string()).env.traffic.spawn_radius, 300);
}

TEST(ExperimentConfig, RelativeNetworkPathsResolveAgainstTheConfigFolder) {
  const fs::path f = WriteConfig("rel.yaml", "network: ../missing_dir/x.net.xml\n");
  try {
    LoadExperimentConfig(f.string());
    FAIL() << "a missing network was accepted";
  } catch (const ConfigError& e) {
    const std::string expected = (f.parent_path() / "../missing_dir/x.net.xml").string();
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(ExperimentConfig, BadValuesAreNamed) {
  auto error_of = [](const std::string& text) {
    try {
      LoadExperimentConfig(WriteConfig("bad.yaml", text).string());
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error_of("network: town01\ntraffic: {backend: carla}\n"), "traffic.backend");
  EXPECT_EQ(error_of("network: town01\ntraffic: {signal_mode: disco}\n"), "traffic.signal_mode");
  EXPECT_EQ(error_of("network: town01\nego: {mass: -3}\n"), "ego.mass");
  EXPECT_EQ(error_of("network: town01\nexpect: {happiness: {min: 1}}\n"), "expect.happiness");
  EXPECT_EQ(error_of("network: town01\nseeds: []\n"), "seeds");
  EXPECT_EQ(error_of("network: town01\nautopilot: {time_gapp: 1}\n"), "autopilot.time_gapp");
  EXPECT_EQ(error_of("network: town01\ndt: .nan\n"), "dt");
  EXPECT_EQ(error_of("network: town01\nego: {mass: .nan}\n"), "ego.mass");
  EXPECT_EQ(error_of("network: town01\ntraffic: {cycle_scale: .nan}\n"), "traffic.cycle_scale");
  EXPECT_EQ(error_of("network: town01\ntraffic: {sense_radius: 0}\n"), "traffic.sense_radius");
  EXPECT_EQ(error_of("network: town01\nautopilot: {time_gap: .inf}\n"), "autopilot.time_gap");
  EXPECT_EQ(error_of("network: town01\nseeds: [0, 0]\n"), "seeds");
  EXPECT_EQ(error_of("network: town01\nexpect: {driving_score: {min: .nan}}\n"), "expect.driving_score");
  EXPECT_EQ(error_of("network: town01\nexpect: {driving_score: {min: 0.9, max: 0.5}}\n"), "expect.driving_score");
  EXPECT_EQ(error_of("network: town01\nexpect: {driving_score: {min: 90}}\n"), "expect.driving_score");
  EXPECT_EQ(error_of("network: town01\nexpect: {driving_score: {min: 0.9, max: 1}}\n"), "accepted");
  EXPECT_EQ(error_of("network: town01\ndt: 0.0333\n"), "dt");  // SUMO counts whole milliseconds
  // Per-episode bounds: scores are fractions, counts are >= 0, the metric must exist.
  EXPECT_EQ(error_of("network: town01\nexpect: {episode: {collisions: {max: 0}, route_completion: {min: 1}}}\n"),
            "accepted");
  EXPECT_EQ(error_of("network: town01\nexpect: {episode: {red_light: {max: 2}}}\n"), "accepted");
  EXPECT_EQ(error_of("network: town01\nexpect: {episode: {collisions: {max: -1}}}\n"), "expect.episode.collisions");
  EXPECT_EQ(error_of("network: town01\nexpect: {episode: {driving_score: {min: 2}}}\n"),
            "expect.episode.driving_score");
  EXPECT_EQ(error_of("network: town01\nexpect: {episode: {crashes: {max: 0}}}\n"), "expect.episode.crashes");
}

// ppo.towns: each name resolves like `network`; an empty list, an unknown town and a .sumocfg
// background are refused under the key.
TEST(ExperimentConfig, TrainingTownsResolveAndBadOnesAreNamed) {
  const ExperimentConfig c =
      LoadExperimentConfig(WriteConfig("towns.yaml", "network: town01\nppo: {towns: [town02, town03]}\n").string());
  ASSERT_EQ(c.train_towns.size(), 2u);
  EXPECT_EQ(fs::path(c.train_towns[0]).filename(), "town02.net.xml");
  EXPECT_EQ(fs::path(c.train_towns[1]).filename(), "town03.net.xml");
  EXPECT_TRUE(fs::exists(c.train_towns[1]));
  EXPECT_TRUE(LoadExperimentConfig(WriteConfig("one.yaml", "network: town01\n").string()).train_towns.empty());
  for (const char* bad : {"ppo: {towns: []}\n", "ppo: {towns: [town09]}\n"}) {
    try {
      LoadExperimentConfig(WriteConfig("bad_towns.yaml", std::string("network: town01\n") + bad).string());
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "ppo.towns") << bad;
    }
  }
}

// Channel keys and sources are checked against the one table, with the file and key named.
TEST(ExperimentConfig, ObservationSourcesAreCheckedWhereTheyAreRead) {
  auto message_of = [](const std::string& text) {
    const std::string file = WriteConfig("obs.yaml", text).string();
    try {
      LoadExperimentConfig(file);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), file);
      return e.key() + ": " + e.what();
    }
    return std::string("accepted");
  };
  const std::string bogus = message_of("network: town01\nobservation: {road: bogus}\n");
  EXPECT_EQ(bogus.rfind("observation.road: ", 0), 0u) << bogus;
  EXPECT_NE(bogus.find("gt, predicted, off"), std::string::npos) << bogus;
  EXPECT_EQ(message_of("network: town01\nobservation: {route: gt_binary}\n").rfind("observation.route: ", 0), 0u);
  EXPECT_EQ(message_of("network: town01\nobservation: {wheels: gt}\n").rfind("observation.wheels: ", 0), 0u);
  const ExperimentConfig c = LoadExperimentConfig(
      WriteConfig("obs.yaml", "network: town01\nobservation: {stop_zone: measurement_binary, route: heatmap}\n")
          .string());
  EXPECT_EQ(c.env.observation.source(ChannelKey::StopZone), SourceKind::MeasurementBinary);
  EXPECT_EQ(c.env.observation.source(ChannelKey::Route), SourceKind::Heatmap);
  EXPECT_EQ(c.env.observation.source(ChannelKey::Road), SourceKind::Gt);
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// The key and the whole message of the error a config gets ("accepted" when none).
std::pair<std::string, std::string> Refusal(const std::string& text) {
  try {
    LoadExperimentConfig(WriteConfig("refused.yaml", text).string());
  } catch (const ConfigError& e) {
    return {e.key(), std::string(e.what())};
  }
  return {"accepted", ""};
}

// Every number is finite and in its documented range; the message gives the range with its unit.
TEST(ExperimentConfig, EveryNumberIsBoundedWithItsUnit) {
  const std::vector<std::array<std::string, 3>> cases = {
      {"bev: {pixels_per_meter: 1e9}", "bev.pixels_per_meter", "px/m"},
      {"ego: {mass: 1e9}", "ego.mass", "kg"},
      {"ego: {max_steer_deg: 90}", "ego.max_steer_deg", "deg"},
      {"ego: {substeps: 0}", "ego.substeps", "sub-steps"},
      {"ego: {cg_to_front: 3, wheelbase: 2.7}", "ego.cg_to_front", "wheelbase"},
      {"traffic: {cycle_scale: 1e6}", "traffic.cycle_scale", "[0.1, 10]"},
      {"traffic: {vehicles: 2000000000}", "traffic.vehicles", "vehicles"},
      {"traffic: {pedestrians: -1}", "traffic.pedestrians", "pedestrians"},
      {"traffic: {sense_radius: 1e7}", "traffic.sense_radius", "m"},
      {"traffic: {spawn_radius: -1}", "traffic.spawn_radius", "m"},
      {"sensors: {gyro_std: -1}", "sensors.gyro_std", "rad/s"},
      {"autopilot: {max_speed: 1000}", "autopilot.max_speed", "m/s"},
      {"autopilot: {perturbation: {probability: 2}}", "autopilot.perturbation.probability", "[0, 1]"},
      {"autopilot: {perturbation: {duration: [0.5, 1e4]}}", "autopilot.perturbation.duration", "s"},
      {"monitors: {light_distance: -1}", "monitors.light_distance", "m"},
      {"observation: {heatmap_sigma_m: 0}", "observation.heatmap_sigma_m", "m"},
      {"random_routes: {count: 2, min_length: .nan}", "random_routes.min_length", "m"},
      {"ppo: {gae_lambda: 2}", "ppo.gae_lambda", "[0, 1]"},
      {"ppo: {n_envs: 100000}", "ppo.n_envs", "worker processes"},
      {"ppo: {collect_threads: -1}", "ppo.collect_threads", "ppo.threads"},
      {"ppo: {total_steps: 1e30}", "ppo.total_steps", "env steps"},
      {"ppo: {seed: -1}", "ppo.seed", "[0,"},
      {"ppo: {vehicles: [0, 2000000]}", "ppo.vehicles", "<= 100000"},
      {"ppo: {eval: {limit: 0}}", "ppo.eval.limit", "routes"},
      {"ppo: {imitation_coef: 1, expert_envs: -1}", "ppo.expert_envs", "0 <= expert_envs < n_envs = 6"},
      {"ppo: {n_envs: 2, imitation_coef: 1, expert_envs: 2}", "ppo.expert_envs", "n_envs = 2, got 2"},
      {"ppo: {n_envs: 2, expert_envs: 1}", "ppo.expert_envs", "ppo.imitation_coef > 0"},
      {"ppo: {expert_env_policy_prob: 1.5}", "ppo.expert_env_policy_prob", "[0, 1]"},
      {"ppo: {expert_env_policy_prob: -0.1}", "ppo.expert_env_policy_prob", "[0, 1]"},
      {"ppo: {pretrain_updates: 4}", "ppo.pretrain_steps", "set both > 0"},
      {"ppo: {pretrain_steps: 100}", "ppo.pretrain_updates", "got 0 and 100"},
      {"ppo: {pretrain_updates: -1, pretrain_steps: 5}", "ppo.pretrain_updates", "updates"},
      {"observation: {previous_action: 3}", "observation.previous_action", "true or false"},
  };
  for (const auto& [yaml, key, unit] : cases) {
    const auto [got_key, message] = Refusal("network: town01\n" + yaml + "\n");
    EXPECT_EQ(got_key, key) << yaml;
    EXPECT_NE(message.find(unit), std::string::npos) << yaml << " -> " << message;
  }
  // The documented ranges include the defaults and the shipped values.
  EXPECT_EQ(Refusal("network: town01\nbev: {size: 96, pixels_per_meter: 2.5}\nego: {mass: 1500}\n").first, "accepted");
}

TEST(ExperimentConfig, NetCropLandsInTheTrafficConfig) {
  EXPECT_EQ(LoadExperimentConfig(WriteConfig("crop0.yaml", "network: town01\n").string()).env.traffic.net_crop, "auto");
  const fs::path f = WriteConfig("crop.yaml", "network: town01\ntraffic: {net_crop: off, net_crop_cache: crops}\n");
  const TrafficConfig t = LoadExperimentConfig(f.string()).env.traffic;
  EXPECT_EQ(t.net_crop, "off");
  EXPECT_EQ(fs::path(t.net_crop_cache), f.parent_path() / "crops") << "relative to the config's folder";
  const auto [key, message] = Refusal("network: town01\ntraffic: {net_crop: maybe}\n");
  EXPECT_EQ(key, "traffic.net_crop");
  EXPECT_NE(message.find("auto"), std::string::npos) << message;
}

// A list or ~ where a value or a section goes says what was expected, not "unknown key".
TEST(ExperimentConfig, WrongShapesSayWhatWasExpected) {
  const std::vector<std::array<std::string, 3>> cases = {
      {"traffic: [1, 2]", "traffic", "expected a mapping"},
      {"traffic: ~", "traffic", "expected a mapping"},
      {"traffic: 5", "traffic", "expected a mapping"},
      {"traffic: {vehicles: ~}", "traffic.vehicles", "expected an integer, got ~"},
      {"ego: {mass: [1, 2]}", "ego.mass", "expected a number, got a list"},
      {"seeds: ~", "seeds", "expected a list of integers"},
  };
  for (const auto& [yaml, key, expected] : cases) {
    const auto [got_key, message] = Refusal("network: town01\n" + yaml + "\n");
    EXPECT_EQ(got_key, key) << yaml;
    EXPECT_NE(message.find(expected), std::string::npos) << yaml << " -> " << message;
  }
}

// yaml-cpp would keep the first of two equal keys: refused, naming both lines.
TEST(ExperimentConfig, KeyGivenTwiceIsRefusedNamingBothLines) {
  const auto [key, message] = Refusal("network: town01\ntraffic:\n  vehicles: 3\n  vehicles: 5\n");
  EXPECT_EQ(key, "traffic.vehicles");
  EXPECT_NE(message.find("lines 3 and 4"), std::string::npos) << message;
  EXPECT_EQ(Refusal("network: town01\nname: a\nname: b\n").first, "name");
}

TEST(ExperimentConfig, EmptyRouteListAndZeroLimitAreRefused) {
  EXPECT_EQ(Refusal("network: town01\nroutes: []\n").first, "routes");
  EXPECT_EQ(Refusal("network: town01\nroute_limit: 0\n").first, "route_limit");
  EXPECT_EQ(Refusal("network: town01\nscenario: {routes: [], network: town01}\n").first, "scenario.routes");
  EXPECT_EQ(Refusal("network: town01\nroute_limit: 1\n").first, "accepted");
}

TEST(ExperimentConfig, NetworkThatIsAFolderIsRefused) {
  const auto [key, message] = Refusal(std::string("network: ") + SD_SOURCE_DIR + "/networks/town01\n");
  EXPECT_EQ(key, "network");
  EXPECT_NE(message.find("folder"), std::string::npos) << message;
}

// `name:` names runs/<name>/: a path that would leave runs/ is refused.
TEST(ExperimentConfig, RunNameCannotLeaveTheRunsFolder) {
  EXPECT_EQ(Refusal("network: town01\nname: ../../x\n").first, "name");
  EXPECT_EQ(Refusal("network: town01\nname: a/b\n").first, "name");
  EXPECT_EQ(Refusal("network: town01\nname: '..'\n").first, "name");
  EXPECT_EQ(Refusal("network: town01\nname: smoke-v2.1_x\n").first, "accepted");
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// The ranges admit every shipped study (collect*.yaml have a section of their own, read by
// collect: tests/experiments/collect_config_test.cpp).
TEST(ExperimentConfig, ShippedConfigsAreInRange) {
  int read = 0;
  for (const auto& f : fs::directory_iterator(fs::path(SD_SOURCE_DIR) / "experiments/configs")) {
    const std::string name = f.path().filename().string();
    if (f.path().extension() != ".yaml" || name.rfind("perception_", 0) == 0) continue;
    YamlReader y(f.path().string());
    EXPECT_NO_THROW(ReadExperimentConfig(y)) << name;
    if (name.rfind("collect", 0) != 0) {
      EXPECT_NO_THROW(y.RejectUnused()) << name;
    }
    ++read;
  }
  EXPECT_GE(read, 10);
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// The real-city configs read their nets from ../shared/real-networks beside the checkout:
// they load where it is, and exit 2 saying where to put it where it is not (a clean clone).
TEST(ExperimentConfig, RealCityConfigsNameTheMissingNetAndWhereItGoes) {
  for (const std::string name : {"real_bologna", "real_ingolstadt"}) {
    const fs::path shipped = fs::path(SD_SOURCE_DIR) / "experiments/configs" / (name + ".yaml");
    ASSERT_TRUE(fs::exists(shipped)) << shipped;
    const fs::path dir = sd_test::TestTempRootPath() / "clean_clone" / "experiments" / "configs";
    fs::create_directories(dir);
    fs::copy_file(shipped, dir / (name + ".yaml"), fs::copy_options::overwrite_existing);
    try {
      LoadExperimentConfig((dir / (name + ".yaml")).string());
      ADD_FAILURE() << name << " loaded without its net";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "network");
      EXPECT_NE(e.problem().find("not found"), std::string::npos) << e.problem();
      EXPECT_NE(e.hint().find("../shared/real-networks"), std::string::npos) << e.hint();
    }
    const fs::path shared = fs::path(SD_SOURCE_DIR) / "../shared/real-networks";
    if (!fs::exists(shared)) continue;  // the loading half needs the nets
    const ExperimentConfig c = LoadExperimentConfig(shipped.string());
    EXPECT_EQ(c.routes.random_count, 12);
    EXPECT_EQ(c.env.traffic.vehicles, 40);
    EXPECT_EQ(c.seeds, (std::vector<int>{0, 1, 2}));
  }
}

}  // namespace
}  // namespace sd
