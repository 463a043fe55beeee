#include "experiments/experiment_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>

#include "core/channel_key.hpp"
#include "core/config_error.hpp"
#include "experiments/camera_config_reader.hpp"
#include "experiments/data_dir.hpp"
#include "experiments/expect_check.hpp"
#include "experiments/network_fixes.hpp"
#include "experiments/scenario_config.hpp"
#include "experiments/yaml_json.hpp"
#include "experiments/yaml_reader.hpp"
#include "perception/json_config.hpp"
#include "sumo_bridge/net_crop.hpp"
#include "sumo_bridge/signal_programmes.hpp"

namespace sd {
namespace fs = std::filesystem;

std::string NetworksDir() {
  if (const char* env = std::getenv("SUMODRIVE_NETWORKS")) return env;
  return DataPath("networks");
}

std::string ResolveNetwork(const std::string& value, const std::string& base_dir, const std::string& config_file) {
  const bool is_path = value.find('/') != std::string::npos || (value.size() > 8 && value.ends_with(".net.xml"));
  fs::path p;
  if (is_path) {
    p = fs::path(value);
    if (p.is_relative()) p = fs::path(base_dir) / p;
  } else {
    p = fs::path(NetworksDir()) / value / (value + ".net.xml");
  }
  if (!fs::exists(p))
    throw ConfigError(config_file, "network", "network '" + value + "' not found (looked for " + p.string() + ")",
                      value.find("real-networks/") != std::string::npos
                          ? "the real networks are not in the repository: put the real-networks folder at "
                            "../shared/real-networks beside the checkout (README, \"Real cities\"), or point "
                            "`network:` at your copy"
                          : "name a bundled town (town01, town02, town03) or a path to a .net.xml");
  if (!fs::is_regular_file(p))
    throw ConfigError(config_file, "network", "'" + value + "' is " + (fs::is_directory(p) ? "a folder" : "not a file"),
                      "give the .net.xml inside it, or a bundled town's name");
  return fs::weakly_canonical(p).string();
}

namespace {

constexpr int kMaxPopulation = 100000;  // background vehicles or pedestrians, whatever the net
constexpr int kMaxRoutes = 100000;      // routes of one config
constexpr int kMaxCount = 1000000;      // generic upper bound of counts (steps per update, epochs, ...)

// A number key with its documented range: [lo, hi], or (lo, hi] when `open_lo`; `unit` SI.
struct Bounded {
  const char* key;
  double* value;
  double lo, hi;
  const char* unit;
  bool open_lo = false;
};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Reads `section.key` into each number that the config gives; each finite and in its range.
void ReadNumbers(YamlReader& y, const std::string& section, std::initializer_list<Bounded> keys) {
  for (const Bounded& b : keys) {
    const std::string key = section + "." + b.key;
    if (y.Read(key, *b.value)) CheckRange(y.file(), key, *b.value, b.lo, b.hi, b.unit, b.open_lo);
  }
}

// An integer key in [lo, hi] (left as is when absent).
void ReadInt(YamlReader& y, const std::string& key, int& value, int lo, int hi, const char* unit = "") {
  if (y.Read(key, value)) CheckRange(y.file(), key, value, lo, hi, unit, false);
}

// <key>: {min, max}, at least one of them, min <= max: fractions in [0, 1] for the scores,
// counts >= 0 for the rest (per-episode infraction counts).
ExpectBound ReadExpectBound(YamlReader& y, const std::string& key, const std::string& metric, bool fraction) {
  ExpectBound b;
  b.metric = metric;
  b.has_min = y.Read(key + ".min", b.min);
  b.has_max = y.Read(key + ".max", b.max);
  auto in_range = [&](double v) { return v >= 0 && (!fraction || v <= 1) && std::isfinite(v); };  // false for NaN
  if (!b.has_min && !b.has_max) throw ConfigError(y.file(), key, "expected min and/or max", "e.g. {min: 0.9}");
  if ((b.has_min && !in_range(b.min)) || (b.has_max && !in_range(b.max)))
    throw ConfigError(y.file(), key, fraction ? "bounds are scores, fractions in [0, 1]" : "bounds are counts, >= 0");
  if (b.has_min && b.has_max && b.min > b.max)
    throw ConfigError(y.file(), key, "min is above max: no episode could meet it");
  return b;
}

bool IsScore(const std::string& m) {
  return m == "driving_score" || m == "route_completion" || m == "infraction_score";
}

// expect: {<score>: {min, max}, episode: {<score or count>: {min, max}}}.
void ReadExpect(YamlReader& y, ExperimentConfig& c) {
  for (const std::string& metric : y.Keys("expect")) {
    if (metric == "episode") continue;
    if (!IsScore(metric))
      throw ConfigError(
          y.file(), "expect." + metric, "unknown metric",
          "use driving_score, route_completion, infraction_score, or episode: {...} for per-episode bounds");
    c.expect.push_back(ReadExpectBound(y, "expect." + metric, metric, true));
  }
  for (const std::string& metric : y.Keys("expect.episode")) {
    const std::string key = "expect.episode." + metric;
    if (!IsScore(metric) && !IsEpisodeCountMetric(metric))
      throw ConfigError(y.file(), key, "unknown metric",
                        "use a score, collisions, or an infraction: " + EpisodeCountMetricNames());
    c.expect_episode.push_back(ReadExpectBound(y, key, metric, IsScore(metric)));
  }
}

void ReadVehicle(YamlReader& y, VehicleParams& v) {
  ReadNumbers(y, "ego",
              {{"mass", &v.mass, 50, 1e5, "kg"},
               {"yaw_inertia", &v.yaw_inertia, 10, 1e7, "kg m^2"},
               {"wheelbase", &v.wheelbase, 0.5, 20, "m"},
               {"cg_to_front", &v.cg_to_front, 0, 20, "m"},
               {"length", &v.length, 0.5, 30, "m"},
               {"width", &v.width, 0.3, 5, "m"},
               {"cornering_stiffness_front", &v.cornering_stiffness_front, 0, 1e7, "N/rad", true},
               {"cornering_stiffness_rear", &v.cornering_stiffness_rear, 0, 1e7, "N/rad", true},
               {"friction", &v.friction, 0, 3, "", true},
               {"max_engine_force", &v.max_engine_force, 0, 1e6, "N"},
               {"max_power", &v.max_power, 0, 1e7, "W"},
               {"max_brake_force", &v.max_brake_force, 0, 1e6, "N"},
               {"drag_area", &v.drag_area, 0, 20, "m^2"},
               {"rolling_resistance", &v.rolling_resistance, 0, 1, ""},
               {"max_steer", &v.max_steer, 0, 1.5, "rad", true},
               {"max_steer_rate", &v.max_steer_rate, 0, 20, "rad/s", true},
               {"blend_speed_low", &v.blend_speed_low, 0, 50, "m/s"},
               {"blend_speed_high", &v.blend_speed_high, 0, 50, "m/s"}});
  double deg = 0;
  if (y.Read("ego.max_steer_deg", deg)) {
    CheckRange(y.file(), "ego.max_steer_deg", deg, 0, 85, "deg", true);
    v.max_steer = DegToRad(deg);
  }
  ReadInt(y, "ego.substeps", v.substeps, 1, 100, "RK4 sub-steps per tick");
  if (v.cg_to_front >= v.wheelbase)
    throw ConfigError(y.file(), "ego.cg_to_front", "the centre of gravity must lie between the axles",
                      "expected cg_to_front < wheelbase (m)");
  if (v.blend_speed_low > v.blend_speed_high)
    throw ConfigError(y.file(), "ego.blend_speed_low", "expected blend_speed_low <= blend_speed_high (m/s)");
}

// The signal programme keys (sumo_bridge/signal_programmes.hpp).
void ReadSignals(YamlReader& y, TrafficConfig& t) {
  y.Read("traffic.signal_mode", t.signal_mode);
  y.Read("traffic.signal_convention", t.signal_convention);
  ReadNumbers(y, "traffic",
              {{"cycle_scale", &t.cycle_scale, 0.1, 10, ""},
               {"yellow_scale", &t.yellow_scale, 0.1, 10, ""},
               {"all_red", &t.all_red, 0, 10, "s"},
               {"red_light_runners", &t.red_light_runners, 0, 1, "(fraction of the vehicles)"},
               {"red_runner_time", &t.red_runner_time, 0, 60, "s", true}});
  const std::string& m = t.signal_mode;
  if (!IsSignalMode(m))
    throw ConfigError(y.file(), "traffic.signal_mode", "unknown value '" + m + "'",
                      "use sumo, static (or scaled), actuated, delay_based or off");
  const std::string& v = t.signal_convention;
  if (!IsSignalConvention(v))
    throw ConfigError(y.file(), "traffic.signal_convention", "unknown value '" + v + "'", "use net, eu or us");
}

void ReadTraffic(YamlReader& y, TrafficConfig& t) {
  // Upper bounds here are absolute; the network's own (from its lane lengths) is checked
  // where the network is read (sumo_bridge/town_loader.hpp, CheckPopulation).
  ReadInt(y, "traffic.vehicles", t.vehicles, 0, kMaxPopulation, "vehicles");
  ReadInt(y, "traffic.pedestrians", t.pedestrians, 0, kMaxPopulation, "pedestrians");
  y.Read("traffic.backend", t.backend);
  ReadNumbers(y, "traffic",
              {{"sense_radius", &t.sense_radius, 0, 1000, "m", true}, {"spawn_radius", &t.spawn_radius, 0, 1e6, "m"}});
  ReadSignals(y, t);
  y.Read("traffic.sumo_warnings", t.sumo_warnings);
  y.Read("traffic.net_crop", t.net_crop);
  if (!IsNetCropMode(t.net_crop))
    throw ConfigError(y.file(), "traffic.net_crop", "unknown value '" + t.net_crop + "'",
                      "use auto (cut nets more than 4 km across to each route's corridor), on or off");
  if (y.Read("traffic.net_crop_cache", t.net_crop_cache) && fs::path(t.net_crop_cache).is_relative())
    t.net_crop_cache = (fs::path(y.dir()) / t.net_crop_cache).string();
  if (t.backend != "libsumo" && t.backend != "libtraci")
    throw ConfigError(y.file(), "traffic.backend", "unknown backend '" + t.backend + "'", "use libsumo or libtraci");
}

void ReadSensors(YamlReader& y, SensorNoise& n) {
  ReadNumbers(y, "sensors",
              {{"gnss_position_std", &n.gnss_position_std, 0, 100, "m"},
               {"gnss_altitude_std", &n.gnss_altitude_std, 0, 100, "m"},
               {"accel_std", &n.accel_std, 0, 100, "m/s^2"},
               {"gyro_std", &n.gyro_std, 0, 10, "rad/s"},
               {"compass_std", &n.compass_std, 0, kPi, "rad"},
               {"speed_std", &n.speed_std, 0, 50, "m/s"}});
}

// `key: [min, max]` of numbers with 0 <= min <= max <= `limit` (`unit`).
void ReadRange(YamlReader& y, const std::string& key, double& lo, double& hi, double limit, const char* unit) {
  std::vector<std::string> v;
  if (!y.Read(key, v)) return;
  try {
    if (v.size() != 2) throw std::invalid_argument("size");
    lo = std::stod(v[0]);
    hi = std::stod(v[1]);
  } catch (const std::exception&) {
    throw ConfigError(y.file(), key, "expected [min, max] (two numbers)", "e.g. " + key + ": [0.1, 0.4]");
  }
  CheckRange(y.file(), key, lo, 0, limit, unit, false);
  CheckRange(y.file(), key, hi, 0, limit, unit, false);
  if (!(hi >= lo)) throw ConfigError(y.file(), key, "expected min <= max");
}

void ReadAutopilot(YamlReader& y, AutopilotConfig& a) {
  ReadNumbers(y, "autopilot",
              {{"time_gap", &a.time_gap, 0, 10, "s"},
               {"min_gap", &a.min_gap, 0, 50, "m"},
               {"comfort_decel", &a.comfort_decel, 0, 15, "m/s^2", true},
               {"max_lateral_accel", &a.max_lateral_accel, 0, 15, "m/s^2", true},
               {"speed_factor", &a.speed_factor, 0, 5, "x the lane's limit", true},
               {"max_speed", &a.max_speed, 0, 70, "m/s", true},
               {"queue_speed", &a.queue_speed, 0, 30, "m/s"},
               {"hard_decel", &a.hard_decel, 0, 20, "m/s^2", true},
               {"kerb_watch", &a.kerb_watch, 0, 50, "m"},
               {"pass_margin", &a.pass_margin, 0, 5, "m"},
               {"max_nudge", &a.max_nudge, 0, 5, "m"},
               {"vehicle_margin", &a.vehicle_margin, 0, 5, "m"}});
  a.perturbation.enabled = y.Has("autopilot.perturbation");  // on when the section is given
  ReadPerturbation(y, "autopilot.perturbation", a.perturbation);
}

void ReadRoutes(YamlReader& y, RouteSource& r, const std::string& section) {
  const std::string base = section.empty() ? "routes" : section + ".routes";
  std::vector<std::string> v;
  if (y.Read(base, v)) {
    if (v.empty())
      throw ConfigError(y.file(), base, "expected train, test, all or a list of route ids, got an empty list",
                        "remove the key for the test split");
    if (v.size() == 1 && (v[0] == "train" || v[0] == "test" || v[0] == "all"))
      r.split = v[0];
    else
      r.ids = v;
  }
  const std::string pre = section.empty() ? "" : section + ".";
  if (y.Read(pre + "routes_file", r.file) && fs::path(r.file).is_relative())
    r.file = (fs::path(y.dir()) / r.file).string();
  ReadInt(y, pre + "route_limit", r.limit, 1, kMaxRoutes, "routes (remove the key for all)");
  ReadInt(y, pre + "random_routes.count", r.random_count, 0, kMaxRoutes, "routes");
  ReadNumbers(y, pre + "random_routes",
              {{"min_length", &r.random_min_length, 0, 1e6, "m", true},
               {"max_length", &r.random_max_length, 0, 1e6, "m", true}});
  y.Read(pre + "random_routes.seed", r.random_seed);
  y.Read(pre + "allow_turnarounds", r.allow_turnarounds);
  if (r.random_max_length < r.random_min_length)
    throw ConfigError(y.file(), pre + "random_routes.max_length", "expected min_length <= max_length (m)");
}

// ppo.towns: names or paths, each resolved like `network`; not with a .sumocfg background.
void ReadTrainTowns(YamlReader& y, ExperimentConfig& c) {
  std::vector<std::string> towns;
  if (!y.Read("ppo.towns", towns)) return;
  if (towns.empty())
    throw ConfigError(y.file(), "ppo.towns", "expected at least one town", "e.g. ppo.towns: [town01, town02, town03]");
  if (!c.sumocfg.empty())
    throw ConfigError(y.file(), "ppo.towns", "a .sumocfg scenario has one net; training towns cannot replace it",
                      "drop ppo.towns or scenario.sumocfg");
  for (const std::string& t : towns) try {
      c.train_towns.push_back(ResolveNetwork(t, y.dir(), y.file()));
    } catch (const ConfigError& e) {
      throw ConfigError(y.file(), "ppo.towns", e.problem(), e.hint());
    }
}

// ppo.expert_envs (after n_envs and imitation_coef): 0 <= K < n_envs, and only with imitation.
void ReadExpertEnvs(YamlReader& y, PpoConfig& p) {
  if (!y.Read("ppo.expert_envs", p.expert_envs)) return;
  if (p.expert_envs < 0 || p.expert_envs >= p.n_envs)
    throw ConfigError(
        y.file(), "ppo.expert_envs",
        "expected 0 <= expert_envs < n_envs = " + std::to_string(p.n_envs) + ", got " + std::to_string(p.expert_envs),
        "leave at least one env to the policy, e.g. ppo.expert_envs: 2 of 6");
  if (p.expert_envs > 0 && p.imitation_coef <= 0)
    throw ConfigError(y.file(), "ppo.expert_envs", "expert-driven envs feed the imitation term only",
                      "set ppo.imitation_coef > 0, or ppo.expert_envs: 0");
}

// ppo.pretrain_updates / pretrain_steps: behaviour cloning of the autopilot first (both or neither).
void ReadPretrain(YamlReader& y, PpoConfig& p) {
  ReadInt(y, "ppo.pretrain_updates", p.pretrain_updates, 0, kMaxCount, "updates (0 = no behaviour cloning first)");
  ReadInt(y, "ppo.pretrain_steps", p.pretrain_steps, 0, kMaxCount, "minibatches");
  if ((p.pretrain_updates > 0) != (p.pretrain_steps > 0))
    throw ConfigError(y.file(), p.pretrain_updates > 0 ? "ppo.pretrain_steps" : "ppo.pretrain_updates",
                      "behaviour cloning needs both pretrain_updates (rollouts of the autopilot) and pretrain_steps "
                      "(minibatches on them); got " +
                          std::to_string(p.pretrain_updates) + " and " + std::to_string(p.pretrain_steps),
                      "set both > 0, or both 0 (no pretraining)");
}

void ReadPpo(YamlReader& y, ExperimentConfig& c) {
  PpoConfig& p = c.ppo;
  ReadNumbers(y, "ppo",
              {{"learning_rate", &p.learning_rate, 0, 1, "", true},
               {"adam_eps", &p.adam_eps, 0, 1, "", true},
               {"gamma", &p.gamma, 0, 1, "(a discount)", true},
               {"gae_lambda", &p.gae_lambda, 0, 1, ""},
               {"clip_range", &p.clip_range, 0, 1, "", true},
               {"value_coef", &p.value_coef, 0, 100, ""},
               {"entropy_coef", &p.entropy_coef, 0, 100, ""},
               {"exploration_coef", &p.exploration_coef, 0, 100, ""},
               {"max_grad_norm", &p.max_grad_norm, 0, 1e6, "", true},
               {"target_kl", &p.target_kl, 0, 100, "", true},
               {"init_concentration", &p.init_concentration, 0, 1000, "", true},
               {"worker_timeout", &p.worker_timeout, 0, 86400, "s", true},
               {"time_budget", &p.time_budget, 0, 1e8, "s (0 = none)"},
               {"imitation_coef", &p.imitation_coef, 0, 100, "(0 = off, as ROACH)"},
               {"expert_env_policy_prob", &p.expert_env_policy_prob, 0, 1, "(a probability)"}});
  // Step counts may be written as 1.2e6.
  auto read_steps = [&](const char* key, std::int64_t& v, double lo) {
    double d = static_cast<double>(v);
    if (!y.Read(key, d)) return;
    CheckRange(y.file(), key, d, lo, 1e12, "env steps", false);
    v = static_cast<std::int64_t>(d);
  };
  read_steps("ppo.imitation_decay_steps", p.imitation_decay_steps, 0);
  read_steps("ppo.total_steps", p.total_steps, 1);
  ReadInt(y, "ppo.n_steps", p.n_steps, 1, kMaxCount, "steps per env per update");
  ReadInt(y, "ppo.batch_size", p.batch_size, 1, kMaxCount, "samples");
  ReadInt(y, "ppo.epochs", p.epochs, 1, 10000, "epochs");
  ReadInt(y, "ppo.kl_stops_per_halving", p.kl_stops_per_halving, 0, kMaxCount, "(0 = constant lr)");
  ReadInt(y, "ppo.exploration_horizon", p.exploration_horizon, 0, kMaxCount, "steps");
  y.Read("ppo.normalize_advantage", p.normalize_advantage);
  ReadInt(y, "ppo.n_envs", p.n_envs, 1, 256, "worker processes");
  ReadExpertEnvs(y, p);
  ReadPretrain(y, p);
  ReadInt(y, "ppo.checkpoint_every", p.checkpoint_every, 1, kMaxCount, "updates");
  ReadInt(y, "ppo.eval_every", p.eval_every, 0, kMaxCount, "updates (0 = never)");
  ReadInt(y, "ppo.threads", p.threads, 1, 1024, "threads");
  ReadInt(y, "ppo.collect_threads", p.collect_threads, 0, 1024, "threads (0 = ppo.threads)");
  y.Read("ppo.async_halves", p.async_halves);
  int seed = static_cast<int>(p.seed);
  ReadInt(y, "ppo.seed", seed, 0, std::numeric_limits<int>::max());
  p.seed = static_cast<std::uint64_t>(seed);
  ReadRange(y, "ppo.vehicles", p.vehicles);
  ReadRange(y, "ppo.pedestrians", p.pedestrians);
  ReadRange(y, "ppo.start_offset", p.start_offset);
  y.Read("ppo.device", c.device);
  ReadTrainTowns(y, c);
  y.Read("ppo.eval.routes", c.train_eval.split);
  ReadInt(y, "ppo.eval.limit", c.train_eval.limit, 1, kMaxRoutes, "routes");
  if (y.Read("ppo.eval.seeds", c.train_eval.seeds)) CheckSeeds(y.file(), "ppo.eval.seeds", c.train_eval.seeds);
  if (c.train_eval.split != "train" && c.train_eval.split != "test" && c.train_eval.split != "all")
    throw ConfigError(y.file(), "ppo.eval.routes", "expected train, test or all, got '" + c.train_eval.split + "'");
  if (c.device != "cpu" && c.device != "cuda")
    throw ConfigError(y.file(), "ppo.device", "expected cpu or cuda, got '" + c.device + "'");
}

// observation.models.*, heatmap_sigma_m, localization, device: the predicted sources' setup.
// A model path given in the config resolves against the config's folder; the defaults are the
// shipped models in the source tree (experiments/models/).
// observation.<key>: <source>, both checked against core/channel_key.hpp's table.
void ReadObservationSources(YamlReader& y, std::map<ChannelKey, SourceKind>& sources) {
  for (const std::string& name : y.Keys("observation")) {
    if (name == "models" || name == "heatmap_sigma_m" || name == "localization" || name == "device" ||
        name == "previous_action")
      continue;
    const std::string path = "observation." + name;
    const std::optional<ChannelKey> key = ParseChannelKey(name);
    if (!key)
      throw ConfigError(
          y.file(), path, "unknown channel key",
          "use one of: " + ChannelKeyNames() + " (or models, heatmap_sigma_m, localization, device, previous_action)");
    std::string source_name;
    y.Read(path, source_name);
    const std::optional<SourceKind> source = ParseSourceKind(source_name);
    if (!source || !SourceAllowed(*key, *source))
      throw ConfigError(y.file(), path, "unknown source '" + source_name + "'",
                        "use one of: " + AllowedSourceNames(*key));
    sources[*key] = *source;
  }
}

void ReadPerception(YamlReader& y, PerceptionConfig& p) {
  const fs::path models = DataPath("experiments/models");
  p.bev_model = (models / "bev_static.pt").string();
  p.route_model = (models / "route.pt").string();
  p.stop_model = (models / "stop.pt").string();
  for (const std::string& key : y.Keys("observation.models")) {
    std::string* path = nullptr;
    if (key == "bev") path = &p.bev_model;
    if (key == "route") path = &p.route_model;
    if (key == "stop") path = &p.stop_model;
    if (!path) throw ConfigError(y.file(), "observation.models." + key, "unknown model", "use bev, route or stop");
    std::string value;
    y.Read("observation.models." + key, value);
    fs::path f(value);
    if (f.is_relative()) f = fs::path(y.dir()) / f;
    *path = f.lexically_normal().string();
  }
  ReadNumbers(y, "observation", {{"heatmap_sigma_m", &p.heatmap_sigma_m, 0, 100, "m", true}});
  // The localiser reads its own keys (LocalizerConfig::Read); each scalar keeps its YAML type.
  nlohmann::json loc = nlohmann::json::object();
  for (const std::string& key : y.Keys("observation.localization")) {
    std::string value;
    y.Read("observation.localization." + key, value);
    loc[key] = YamlToJson(YAML::Node(value));
  }
  JsonConfig jc(loc, y.file(), "observation.localization");
  try {
    p.localization.Read(jc);
  } catch (const ConfigError& e) {  // Validate names the bare key
    if (e.key().rfind("observation.", 0) == 0) throw;
    throw ConfigError(y.file(), "observation.localization." + e.key(), e.problem(), e.hint());
  }
  jc.RejectUnused();
  y.Read("observation.device", p.device);
  if (p.device != "cpu" && p.device.rfind("cuda", 0) != 0)
    throw ConfigError(y.file(), "observation.device", "expected cpu or cuda, got '" + p.device + "'");
}

void ReadBev(YamlReader& y, EnvConfig& env) {
  int size = env.bev.width;
  double ppm = env.bev.pixels_per_meter;
  const bool has_size = y.Read("bev.size", size), has_ppm = y.Read("bev.pixels_per_meter", ppm);
  if (!has_size && !has_ppm) return;
  if (size < 16 || size > 1024) throw ConfigError(y.file(), "bev.size", "expected 16..1024 px", "e.g. 192 or 96");
  CheckRange(y.file(), "bev.pixels_per_meter", ppm, 0.1, 100, "px/m", false);
  env.bev = ScaledBevSpec(size, ppm);
  env.observation.width = env.observation.height = size;
}

// `name:` names the run's folder under runs/: one plain path component.
void CheckRunName(const std::string& file, const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos ||
      name.find('\0') != std::string::npos)
    throw ConfigError(file, "name", "'" + name + "' is not a plain name (it names the folder runs/<name>/)",
                      "use letters, digits, '-', '_' or '.', without '/' and not '..'");
}

}  // namespace

ExperimentConfig ReadExperimentConfig(YamlReader& y) {
  const std::string file = y.file();
  ExperimentConfig c;
  c.file = file;
  c.name = fs::path(file).stem().string();
  if (y.Read("name", c.name)) CheckRunName(file, c.name);
  std::string network = "town01";
  std::string section;
  const std::string scenario_net = ReadScenarioFiles(y, c);  // scenario.sumocfg's net-file, or ""
  const bool named = y.Read("network", network) || y.Read("scenario.network", network);
  if (!y.Has("network") && y.Has("scenario.network")) section = "scenario";
  if (y.Has("scenario")) section = "scenario";
  c.network = named || scenario_net.empty() ? ResolveNetwork(network, y.dir(), file)
                                            : ResolveNetwork(scenario_net, y.dir(), c.sumocfg);
  c.env.net_file = c.network;
  CheckConfigNetwork(y, c);
  ReadRoutes(y, c.routes, section);
  if (section.empty()) ReadRoutes(y, c.routes, "");
  ReadTraffic(y, c.env.traffic);
  ScenarioTrafficDefaults(y, c.env.traffic);
  ReadVehicle(y, c.env.vehicle);
  ReadSensors(y, c.env.noise);
  ReadAutopilot(y, c.autopilot);
  ReadCameraConfig(y, c.env.cameras);
  ReadWeatherConfig(y, c.env.weather);
  y.Read("dt", c.env.dt);
  if (!(c.env.dt > 0 && c.env.dt <= 1)) throw ConfigError(file, "dt", "expected a tick length in (0, 1] s");
  if (std::abs(c.env.dt * 1000 - std::round(c.env.dt * 1000)) > 1e-6)
    throw ConfigError(file, "dt", "expected a whole number of milliseconds (SUMO's clock counts ms)",
                      "e.g. dt: 0.05 or dt: 0.1");
  ReadObservationSources(y, c.observation_given);
  for (const auto& [key, source] : c.observation_given) c.env.observation.sources[key] = source;
  ReadPerception(y, c.env.observation.perception);
  y.Read("observation.previous_action", c.env.observation.previous_action);
  ReadNumbers(y, "monitors",
              {{"stop_zone_length", &c.env.monitors.stop_zone_length, 0, 100, "m", true},
               {"light_distance", &c.env.monitors.light_distance, 0, 500, "m", true}});
  ReadBev(y, c.env);
  ReadPpo(y, c);
  y.Read("seeds", c.seeds);
  CheckSeeds(file, "seeds", c.seeds);
  ReadExpect(y, c);
  return c;
}

void CheckSeeds(const std::string& file, const std::string& key, const std::vector<int>& seeds) {
  if (seeds.empty()) throw ConfigError(file, key, "expected at least one seed");
  std::vector<int> sorted = seeds;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end())
    throw ConfigError(file, key, "seed " + std::to_string(*twice) + " is given twice", "list each seed once");
}

void CheckRange(const std::string& file, const std::string& key, double v, double lo, double hi, const char* unit,
                bool open_lo) {
  const bool in = std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
  if (in) return;
  const std::string range = (open_lo ? "(" : "[") + Num(lo) + ", " + Num(hi) + "]" + (*unit ? " " : "") + unit;
  throw ConfigError(file, key, "expected a number in " + range + ", got " + Num(v),
                    "see the key table in experiments/configs/README.md");
}

ExperimentConfig LoadExperimentConfig(const std::string& file) {
  YamlReader y(file);
  ExperimentConfig c = ReadExperimentConfig(y);
  y.RejectUnused();
  return c;
}

void ReadRange(YamlReader& y, const std::string& key, std::array<int, 2>& range) {
  std::vector<int> v;
  if (!y.Read(key, v)) return;
  if (v.size() != 2 || v[0] < 0 || v[1] < v[0] || v[1] > kMaxPopulation)
    throw ConfigError(y.file(), key, "expected [min, max] with 0 <= min <= max <= " + std::to_string(kMaxPopulation),
                      "e.g. " + key + ": [20, 80]");
  range = {v[0], v[1]};
}

void ReadPerturbation(YamlReader& y, const std::string& section, PerturbationConfig& p) {
  y.Read(section + ".enabled", p.enabled);
  ReadNumbers(y, section,
              {{"probability", &p.probability, 0, 1, "per tick"},
               {"steer_share", &p.steer_share, 0, 1, ""},
               {"cooldown", &p.cooldown, 0, 3600, "s"}});
  ReadRange(y, section + ".steer", p.steer_min, p.steer_max, 1, "(steer action)");
  ReadRange(y, section + ".acc", p.acc_min, p.acc_max, 2, "(acc action)");
  ReadRange(y, section + ".duration", p.duration_min, p.duration_max, 60, "s");
  if (p.duration_max <= 0)
    throw ConfigError(y.file(), section + ".duration", "expected a positive maximum duration (s)");
}

}  // namespace sd
