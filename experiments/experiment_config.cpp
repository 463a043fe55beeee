#include "experiments/experiment_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <optional>

#include "core/channel_key.hpp"
#include "core/config_error.hpp"
#include "experiments/camera_config_reader.hpp"
#include "experiments/data_dir.hpp"
#include "experiments/yaml_json.hpp"
#include "experiments/yaml_reader.hpp"
#include "perception/json_config.hpp"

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
                      "name a bundled town (town01, town02, town03) or a path to a .net.xml");
  return fs::weakly_canonical(p).string();
}

namespace {

// Reads `section.key` into each number that the config gives.
void ReadNumbers(YamlReader& y, const std::string& section,
                 std::initializer_list<std::pair<const char*, double*>> keys) {
  for (const auto& [key, value] : keys)
    if (y.Read(section + "." + key, *value) && !std::isfinite(*value))
      throw ConfigError(y.file(), section + "." + key, "expected a finite number", "not .nan or .inf");
}

// expect.<metric>: {min, max}: fractions in [0, 1], min <= max, at least one of them.
ExpectBound ReadExpectBound(YamlReader& y, const std::string& metric) {
  const std::string key = "expect." + metric;
  ExpectBound b;
  b.metric = metric;
  b.has_min = y.Read(key + ".min", b.min);
  b.has_max = y.Read(key + ".max", b.max);
  auto fraction = [](double v) { return v >= 0 && v <= 1; };  // false for NaN
  if (!b.has_min && !b.has_max) throw ConfigError(y.file(), key, "expected min and/or max", "e.g. {min: 0.9}");
  if ((b.has_min && !fraction(b.min)) || (b.has_max && !fraction(b.max)))
    throw ConfigError(y.file(), key, "bounds are scores, fractions in [0, 1]");
  if (b.has_min && b.has_max && b.min > b.max)
    throw ConfigError(y.file(), key, "min is above max: no episode could meet it");
  return b;
}

void ReadVehicle(YamlReader& y, VehicleParams& v) {
  ReadNumbers(y, "ego",
              {{"mass", &v.mass},
               {"yaw_inertia", &v.yaw_inertia},
               {"wheelbase", &v.wheelbase},
               {"cg_to_front", &v.cg_to_front},
               {"length", &v.length},
               {"width", &v.width},
               {"cornering_stiffness_front", &v.cornering_stiffness_front},
               {"cornering_stiffness_rear", &v.cornering_stiffness_rear},
               {"friction", &v.friction},
               {"max_engine_force", &v.max_engine_force},
               {"max_power", &v.max_power},
               {"max_brake_force", &v.max_brake_force},
               {"drag_area", &v.drag_area},
               {"rolling_resistance", &v.rolling_resistance},
               {"max_steer", &v.max_steer},
               {"max_steer_rate", &v.max_steer_rate},
               {"blend_speed_low", &v.blend_speed_low},
               {"blend_speed_high", &v.blend_speed_high}});
  double deg = 0;
  if (y.Read("ego.max_steer_deg", deg)) v.max_steer = DegToRad(deg);
  y.Read("ego.substeps", v.substeps);
  if (v.mass <= 0 || v.wheelbase <= 0 || v.substeps < 1)
    throw ConfigError(y.file(), "ego", "mass, wheelbase and substeps must be positive");
}

// The signal programme keys (sumo_bridge/signal_programmes.hpp).
void ReadSignals(YamlReader& y, TrafficConfig& t) {
  y.Read("traffic.signal_mode", t.signal_mode);
  y.Read("traffic.signal_convention", t.signal_convention);
  ReadNumbers(y, "traffic",
              {{"cycle_scale", &t.cycle_scale},
               {"yellow_scale", &t.yellow_scale},
               {"all_red", &t.all_red},
               {"red_light_runners", &t.red_light_runners},
               {"red_runner_time", &t.red_runner_time}});
  const std::string& m = t.signal_mode;
  if (m != "sumo" && m != "static" && m != "scaled" && m != "actuated" && m != "delay_based" && m != "off")
    throw ConfigError(y.file(), "traffic.signal_mode", "unknown value '" + m + "'",
                      "use sumo, static (or scaled), actuated, delay_based or off");
  const std::string& v = t.signal_convention;
  if (v != "net" && v != "eu" && v != "us")
    throw ConfigError(y.file(), "traffic.signal_convention", "unknown value '" + v + "'", "use net, eu or us");
  if (!(t.cycle_scale >= 0.1 && t.cycle_scale <= 10) || !(t.yellow_scale >= 0.1 && t.yellow_scale <= 10))
    throw ConfigError(y.file(), "traffic.cycle_scale", "scales must be in [0.1, 10]", "e.g. 1.0 (as in the net)");
  if (!(t.all_red >= 0 && t.all_red <= 10))
    throw ConfigError(y.file(), "traffic.all_red", "expected seconds in [0, 10]", "e.g. 2");
  if (!(t.red_light_runners >= 0 && t.red_light_runners <= 1))
    throw ConfigError(y.file(), "traffic.red_light_runners", "expected a fraction of the vehicles in [0, 1]",
                      "e.g. 0.1");
  if (!(t.red_runner_time > 0 && t.red_runner_time <= 60))
    throw ConfigError(y.file(), "traffic.red_runner_time", "expected seconds in (0, 60]", "e.g. 3");
}

void ReadTraffic(YamlReader& y, TrafficConfig& t) {
  y.Read("traffic.vehicles", t.vehicles);
  y.Read("traffic.pedestrians", t.pedestrians);
  y.Read("traffic.backend", t.backend);
  ReadNumbers(y, "traffic", {{"sense_radius", &t.sense_radius}});
  ReadSignals(y, t);
  y.Read("traffic.sumo_warnings", t.sumo_warnings);
  if (t.vehicles < 0 || t.pedestrians < 0)
    throw ConfigError(y.file(), "traffic", "vehicles and pedestrians must be >= 0");
  if (t.backend != "libsumo" && t.backend != "libtraci")
    throw ConfigError(y.file(), "traffic.backend", "unknown backend '" + t.backend + "'", "use libsumo or libtraci");
  if (!(t.sense_radius > 0))
    throw ConfigError(y.file(), "traffic.sense_radius", "expected a positive radius (m)",
                      "actors beyond it are not read, so collisions with them would not be scored; e.g. 60");
}

void ReadSensors(YamlReader& y, SensorNoise& n) {
  ReadNumbers(y, "sensors",
              {{"gnss_position_std", &n.gnss_position_std},
               {"gnss_altitude_std", &n.gnss_altitude_std},
               {"accel_std", &n.accel_std},
               {"gyro_std", &n.gyro_std},
               {"compass_std", &n.compass_std},
               {"speed_std", &n.speed_std}});
}

void ReadRange(YamlReader& y, const std::string& key, double& lo, double& hi) {
  std::vector<std::string> v;
  if (!y.Read(key, v)) return;
  try {
    if (v.size() != 2) throw std::invalid_argument("size");
    lo = std::stod(v[0]);
    hi = std::stod(v[1]);
  } catch (const std::exception&) {
    throw ConfigError(y.file(), key, "expected [min, max] (two numbers)", "e.g. " + key + ": [0.1, 0.4]");
  }
  if (!(lo >= 0) || !(hi >= lo)) throw ConfigError(y.file(), key, "expected 0 <= min <= max");
}

void ReadAutopilot(YamlReader& y, AutopilotConfig& a) {
  ReadNumbers(y, "autopilot",
              {{"time_gap", &a.time_gap},
               {"min_gap", &a.min_gap},
               {"comfort_decel", &a.comfort_decel},
               {"max_lateral_accel", &a.max_lateral_accel},
               {"speed_factor", &a.speed_factor},
               {"max_speed", &a.max_speed},
               {"queue_speed", &a.queue_speed},
               {"hard_decel", &a.hard_decel},
               {"kerb_watch", &a.kerb_watch},
               {"pass_margin", &a.pass_margin},
               {"max_nudge", &a.max_nudge},
               {"vehicle_margin", &a.vehicle_margin}});
  a.perturbation.enabled = y.Has("autopilot.perturbation");  // on when the section is given
  ReadPerturbation(y, "autopilot.perturbation", a.perturbation);
}

void ReadRoutes(YamlReader& y, RouteSource& r, const std::string& section) {
  const std::string base = section.empty() ? "routes" : section + ".routes";
  if (y.Has(base)) {
    std::vector<std::string> v;
    y.Read(base, v);
    if (v.size() == 1 && (v[0] == "train" || v[0] == "test" || v[0] == "all"))
      r.split = v[0];
    else
      r.ids = v;
  }
  const std::string pre = section.empty() ? "" : section + ".";
  if (y.Read(pre + "routes_file", r.file) && fs::path(r.file).is_relative())
    r.file = (fs::path(y.dir()) / r.file).string();
  y.Read(pre + "route_limit", r.limit);
  y.Read(pre + "random_routes.count", r.random_count);
  y.Read(pre + "random_routes.min_length", r.random_min_length);
  y.Read(pre + "random_routes.max_length", r.random_max_length);
  y.Read(pre + "random_routes.seed", r.random_seed);
  if (r.random_count < 0 || r.random_min_length <= 0 || r.random_max_length < r.random_min_length)
    throw ConfigError(y.file(), pre + "random_routes", "need count >= 0 and 0 < min_length <= max_length");
}

void ReadPpo(YamlReader& y, ExperimentConfig& c) {
  PpoConfig& p = c.ppo;
  ReadNumbers(y, "ppo",
              {{"learning_rate", &p.learning_rate},
               {"adam_eps", &p.adam_eps},
               {"gamma", &p.gamma},
               {"gae_lambda", &p.gae_lambda},
               {"clip_range", &p.clip_range},
               {"value_coef", &p.value_coef},
               {"entropy_coef", &p.entropy_coef},
               {"exploration_coef", &p.exploration_coef},
               {"max_grad_norm", &p.max_grad_norm},
               {"target_kl", &p.target_kl},
               {"init_concentration", &p.init_concentration},
               {"worker_timeout", &p.worker_timeout},
               {"time_budget", &p.time_budget},
               {"imitation_coef", &p.imitation_coef}});
  // Step counts may be written as 1.2e6.
  auto read_steps = [&](const char* key, std::int64_t& v) {
    double d = static_cast<double>(v);
    if (y.Read(key, d)) v = static_cast<std::int64_t>(d);
  };
  read_steps("ppo.imitation_decay_steps", p.imitation_decay_steps);
  read_steps("ppo.total_steps", p.total_steps);
  y.Read("ppo.n_steps", p.n_steps);
  y.Read("ppo.batch_size", p.batch_size);
  y.Read("ppo.epochs", p.epochs);
  y.Read("ppo.kl_stops_per_halving", p.kl_stops_per_halving);
  y.Read("ppo.exploration_horizon", p.exploration_horizon);
  y.Read("ppo.normalize_advantage", p.normalize_advantage);
  y.Read("ppo.n_envs", p.n_envs);
  y.Read("ppo.checkpoint_every", p.checkpoint_every);
  y.Read("ppo.eval_every", p.eval_every);
  y.Read("ppo.threads", p.threads);
  int seed = static_cast<int>(p.seed);
  if (y.Read("ppo.seed", seed)) p.seed = static_cast<std::uint64_t>(seed);
  ReadRange(y, "ppo.vehicles", p.vehicles);
  ReadRange(y, "ppo.pedestrians", p.pedestrians);
  ReadRange(y, "ppo.start_offset", p.start_offset);
  y.Read("ppo.device", c.device);
  y.Read("ppo.eval.routes", c.train_eval.split);
  y.Read("ppo.eval.limit", c.train_eval.limit);
  y.Read("ppo.eval.seeds", c.train_eval.seeds);
  auto positive = [&](const char* key, double v) {
    if (!(v > 0)) throw ConfigError(y.file(), std::string("ppo.") + key, "expected a positive number");
  };
  positive("learning_rate", p.learning_rate);
  positive("n_steps", p.n_steps);
  positive("batch_size", p.batch_size);
  positive("epochs", p.epochs);
  positive("n_envs", p.n_envs);
  positive("checkpoint_every", p.checkpoint_every);
  positive("threads", p.threads);
  if (p.gamma <= 0 || p.gamma > 1) throw ConfigError(y.file(), "ppo.gamma", "expected a discount in (0, 1]");
  if (p.imitation_coef < 0 || p.imitation_decay_steps < 0)
    throw ConfigError(y.file(), p.imitation_coef < 0 ? "ppo.imitation_coef" : "ppo.imitation_decay_steps",
                      "expected a number >= 0", "0 turns the imitation loss off (ROACH)");
  if (c.device != "cpu" && c.device != "cuda")
    throw ConfigError(y.file(), "ppo.device", "expected cpu or cuda, got '" + c.device + "'");
}

// observation.models.*, heatmap_sigma_m, localization, device: the predicted sources' setup.
// A model path given in the config resolves against the config's folder; the defaults are the
// shipped models in the source tree (experiments/models/).
// observation.<key>: <source>, both checked against core/channel_key.hpp's table.
void ReadObservationSources(YamlReader& y, std::map<ChannelKey, SourceKind>& sources) {
  for (const std::string& name : y.Keys("observation")) {
    if (name == "models" || name == "heatmap_sigma_m" || name == "localization" || name == "device") continue;
    const std::string path = "observation." + name;
    const std::optional<ChannelKey> key = ParseChannelKey(name);
    if (!key)
      throw ConfigError(y.file(), path, "unknown channel key",
                        "use one of: " + ChannelKeyNames() + " (or models, heatmap_sigma_m, localization, device)");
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
  y.Read("observation.heatmap_sigma_m", p.heatmap_sigma_m);
  if (!(p.heatmap_sigma_m > 0))
    throw ConfigError(y.file(), "observation.heatmap_sigma_m", "expected a positive std (m)", "e.g. 2.0");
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
  if (!(ppm > 0)) throw ConfigError(y.file(), "bev.pixels_per_meter", "expected a positive resolution (px/m)");
  env.bev = ScaledBevSpec(size, ppm);
  env.observation.width = env.observation.height = size;
}

}  // namespace

ExperimentConfig ReadExperimentConfig(YamlReader& y) {
  const std::string file = y.file();
  ExperimentConfig c;
  c.file = file;
  c.name = fs::path(file).stem().string();
  y.Read("name", c.name);
  std::string network = "town01";
  std::string section;
  if (!y.Read("network", network) && y.Read("scenario.network", network)) section = "scenario";
  if (y.Has("scenario")) section = "scenario";
  c.network = ResolveNetwork(network, y.dir(), file);
  c.env.net_file = c.network;
  ReadRoutes(y, c.routes, section);
  if (section.empty()) ReadRoutes(y, c.routes, "");
  ReadTraffic(y, c.env.traffic);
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
  y.Read("monitors.stop_zone_length", c.env.monitors.stop_zone_length);
  y.Read("monitors.light_distance", c.env.monitors.light_distance);
  ReadBev(y, c.env);
  ReadPpo(y, c);
  y.Read("seeds", c.seeds);
  CheckSeeds(file, "seeds", c.seeds);
  for (const std::string& metric : y.Keys("expect")) {
    if (metric != "driving_score" && metric != "route_completion" && metric != "infraction_score")
      throw ConfigError(file, "expect." + metric, "unknown metric",
                        "use driving_score, route_completion or infraction_score");
    c.expect.push_back(ReadExpectBound(y, metric));
  }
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

ExperimentConfig LoadExperimentConfig(const std::string& file) {
  YamlReader y(file);
  ExperimentConfig c = ReadExperimentConfig(y);
  y.RejectUnused();
  return c;
}

void ReadRange(YamlReader& y, const std::string& key, std::array<int, 2>& range) {
  std::vector<int> v;
  if (!y.Read(key, v)) return;
  if (v.size() != 2 || v[0] < 0 || v[1] < v[0])
    throw ConfigError(y.file(), key, "expected [min, max] with 0 <= min <= max", "e.g. " + key + ": [20, 80]");
  range = {v[0], v[1]};
}

void ReadPerturbation(YamlReader& y, const std::string& section, PerturbationConfig& p) {
  y.Read(section + ".enabled", p.enabled);
  y.Read(section + ".probability", p.probability);
  y.Read(section + ".steer_share", p.steer_share);
  y.Read(section + ".cooldown", p.cooldown);
  ReadRange(y, section + ".steer", p.steer_min, p.steer_max);
  ReadRange(y, section + ".acc", p.acc_min, p.acc_max);
  ReadRange(y, section + ".duration", p.duration_min, p.duration_max);
  if (p.probability < 0 || p.probability > 1 || p.steer_share < 0 || p.steer_share > 1)
    throw ConfigError(y.file(), section, "probability and steer_share must be in [0, 1]");
  if (p.duration_max <= 0 || p.cooldown < 0)
    throw ConfigError(y.file(), section + ".duration", "expected a positive duration and cooldown >= 0 (s)");
}

}  // namespace sd
