#include "rl/dataset_collector.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>

#include "core/config_error.hpp"
#include "perception/camera_rig_json.hpp"
#include "perception/dataset/camera_codec.hpp"
#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/dataset_index.hpp"
#include "perception/dataset/dataset_reconcile.hpp"
#include "perception/dataset/dataset_split.hpp"
#include "perception/dataset/episode_reader.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {
namespace fs = std::filesystem;

EpisodePlan PlanEpisode(const CollectConfig& c, int episode) {
  EpisodePlan p;
  p.episode = episode;
  p.town = c.towns.empty() ? 0 : episode % static_cast<int>(c.towns.size());
  std::mt19937_64 rng(SplitMix64(SplitMix64(c.seed) ^ (0x9e37ULL * (static_cast<std::uint64_t>(episode) + 1))));
  auto uniform_int = [&](int lo, int hi) {
    return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
  };
  p.route_draw = rng();
  p.vehicles = uniform_int(c.vehicles[0], c.vehicles[1]);
  p.pedestrians = uniform_int(c.pedestrians[0], c.pedestrians[1]);
  p.weather = c.weather_presets.empty() ? "ClearNoon" : c.weather_presets[rng() % c.weather_presets.size()];
  p.episode_seed = rng() >> 1;
  p.split = IsValidationEpisode(c.seed, episode, c.validation_every) ? "validation" : "train";
  return p;
}

namespace {

std::string Duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600)
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  return buf;
}

DatasetLight ToDatasetLight(SignalState s) {
  switch (s) {
    case SignalState::Green:
      return DatasetLight::Green;
    case SignalState::Yellow:
      return DatasetLight::Yellow;
    case SignalState::Red:
      return DatasetLight::Red;
    default:
      return DatasetLight::None;
  }
}

// The frame of the env's current tick.
void FillFrame(const DrivingEnv& env, int quality, const std::array<double, 2>& expert,
               const std::array<double, 2>& applied, PerturbationKind kind, DatasetFrame& f) {
  const Observation& obs = env.observation();
  const WorldState& w = env.world();
  const EgoState& ego = w.ego;
  const CameraImages& im = obs.cameras;
  f.tick = w.tick;
  f.jpeg.resize(im.count);
  for (int k = 0; k < im.count; ++k) f.jpeg[k] = EncodeJpeg(im.rgb_of(k), im.width, im.height, quality);
  f.bev = obs.bev;
  for (int k = 0; k < 6; ++k) f.measurements[k] = obs.measurements[k];
  f.gnss = {obs.gnss.geo.lat, obs.gnss.geo.lon, obs.gnss.altitude};
  f.imu = {obs.imu.accel_x, obs.imu.accel_y, obs.imu.accel_z, obs.imu.gyro_z, obs.imu.compass};
  f.speed = obs.speed;
  f.pose = {ego.pose.x, ego.pose.y, ego.pose.yaw};
  f.velocity = {ego.vx, ego.vy, ego.yaw_rate};
  // Next sparse targets: the first not yet passed along the route, then the next ones.
  const Route& route = env.route();
  const double s = env.monitor().progress().s;
  int next = 0;
  while (next < static_cast<int>(route.targets.size()) && route.targets[next].s <= s) ++next;
  f.target_index = next;
  const double c = std::cos(ego.pose.yaw), sn = std::sin(ego.pose.yaw);
  for (int k = 0; k < kDatasetTargets; ++k) {
    if (route.targets.empty()) break;
    const int t = std::min(next + k, static_cast<int>(route.targets.size()) - 1);
    const GnssTarget& g = route.targets[t];
    f.target_gnss[2 * k] = g.geo.lat;
    f.target_gnss[2 * k + 1] = g.geo.lon;
    const double dx = g.position.x() - ego.pose.x, dy = g.position.y() - ego.pose.y;
    f.target_ego[2 * k] = static_cast<float>(c * dx + sn * dy);
    f.target_ego[2 * k + 1] = static_cast<float>(-sn * dx + c * dy);
    f.target_command[k] = static_cast<std::uint8_t>(g.command);
  }
  f.red_light = env.monitor().affected_by_red_light(w) ? 1 : 0;
  double d = -1;
  const int line = env.monitor().next_signal(&d);
  f.light_state = static_cast<std::uint8_t>(line >= 0 ? ToDatasetLight(w.stop_lines[line]) : DatasetLight::None);
  f.light_distance = line >= 0 ? static_cast<float>(d) : -1.f;
  f.weather = {static_cast<float>(w.weather.sun_altitude), static_cast<float>(w.weather.sun_azimuth),
               static_cast<float>(w.weather.cloudiness),   static_cast<float>(w.weather.precipitation),
               static_cast<float>(w.weather.wetness),      static_cast<float>(w.weather.fog_density)};
  f.action = {static_cast<float>(applied[0]), static_cast<float>(applied[1])};
  f.expert_action = {static_cast<float>(expert[0]), static_cast<float>(expert[1])};
  f.perturbation = static_cast<std::uint8_t>(kind);
}

EpisodeMeta StartMeta(const CollectConfig& c, const EpisodePlan& p, const DrivingEnv& env, const Route& route) {
  EpisodeMeta m;
  m.episode = p.episode;
  m.town = c.towns[p.town].name;
  m.network = fs::path(env.config().net_file).filename().string();
  m.collection_seed = c.seed;
  m.episode_seed = p.episode_seed;
  m.split = p.split;
  m.route = route.name;
  for (const auto& e : route.edges) m.route_edges += (m.route_edges.empty() ? "" : " ") + e;
  m.vehicles = p.vehicles;
  m.pedestrians = p.pedestrians;
  m.weather_preset = p.weather;
  m.config = c.config_text;
  m.config_name = c.config_name;
  m.dt = env.config().dt;
  for (const auto& cam : env.config().cameras.rig.cameras) m.camera_names.push_back(cam.name);
  m.camera_rig = CameraRigToJson(env.config().cameras.rig).dump();
  m.camera_width = env.observation().cameras.width;
  m.camera_height = env.observation().cameras.height;
  m.bev_planes = env.observation().channels;
  m.bev_height = env.observation().height;
  m.bev_width = env.observation().width;
  m.bev_pixels_per_meter = env.config().bev.pixels_per_meter;
  for (const GnssTarget& t : route.targets) {
    m.target_xy.push_back({t.position.x(), t.position.y()});
    m.target_latlon.push_back({t.geo.lat, t.geo.lon});
    m.target_s.push_back(t.s);
    m.target_command.push_back(static_cast<std::uint8_t>(t.command));
  }
  for (const RouteWaypoint& w : route.waypoints) m.waypoints.push_back({w.position.x(), w.position.y(), w.yaw});
  return m;
}

void ValidateConfig(const CollectConfig& c, const CollectOptions& o) {
  if (c.towns.empty()) throw ConfigError(c.config_name, "collect.towns", "no town to collect in", "e.g. [town01]");
  if (c.autopilot.perturbation.enabled)
    throw ConfigError(c.config_name, "autopilot.perturbation",
                      "the collector perturbs the actions itself (collect.perturbation)",
                      "remove autopilot.perturbation");
  for (const auto& t : c.towns) {
    if (!t.env.cameras.enabled)
      throw ConfigError(c.config_name, "cameras", "the dataset needs the cameras", "add a cameras: section");
    if (t.env.cameras.every_ticks != 1)
      throw ConfigError(c.config_name, "cameras.every_ticks", "the dataset records every tick", "use 1");
  }
  if (o.frames <= 0) throw ConfigError("", "--frames", "expected a positive dataset size", "e.g. --frames 36000");
  if (o.out_dir.empty()) throw ConfigError("", "--out", "expected an output folder");
}

std::uint64_t EpisodeBytes(const std::string& dir, const DatasetIndex& index) {
  std::uint64_t b = 0;
  for (const auto& e : index.episodes) {
    std::error_code ec;
    const auto n = fs::file_size(fs::path(dir) / e.file, ec);
    if (!ec) b += n;
  }
  return b;
}

}  // namespace

CollectSummary CollectDataset(const CollectConfig& c, const CollectOptions& o) {
  ValidateConfig(c, o);
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir))
    throw ConfigError(o.out_dir, "--out", "cannot create the dataset folder (" + ec.message() + ")",
                      "choose a writable --out");
  const std::string index_path = (fs::path(o.out_dir) / "index.json").string();
  DatasetIndex index;
  index.config_name = c.config_name;
  index.config_hash = TextHash(c.config_text);
  index.seed = c.seed;
  index.validation_every = c.validation_every;
  index.dt = c.towns.front().env.dt;
  for (const auto& t : c.towns) index.towns.push_back(t.name);
  const bool has_index = fs::exists(index_path);
  bool has_episodes = false;
  for (const auto& entry : fs::directory_iterator(o.out_dir))
    has_episodes = has_episodes || entry.path().filename().string().starts_with("episode_");
  if ((has_index || has_episodes) && !o.resume)
    throw ConfigError(o.out_dir, "--out", "the folder already holds a dataset",
                      "pass --resume to continue it, or choose another --out");
  if (has_index && o.resume) {
    DatasetIndex old;
    try {
      old = DatasetIndex::Load(index_path);
    } catch (const DatasetError& e) {
      throw ConfigError(index_path, "", std::string("cannot resume: ") + e.what(), "delete the folder to start over");
    }
    if (old.seed != c.seed)
      throw ConfigError(
          index_path, "seed",
          "the dataset was collected with seed " + std::to_string(old.seed) + ", not " + std::to_string(c.seed),
          "resume with --seed " + std::to_string(old.seed) + " or choose another --out");
    if (old.config_hash != index.config_hash)
      throw ConfigError(
          index_path, "config_hash",
          "the dataset was collected with another config (" + old.config_name + ", hash " + old.config_hash + ")",
          "resume with the same config file, or choose another --out");
    index.episodes = old.episodes;
  }
  if (o.resume) ReconcileDatasetIndex(o.out_dir, index, o.quiet);
  index.target_frames = o.frames;

  CollectSummary sum;
  std::int64_t total = index.frames();
  const std::int64_t start_total = total;
  std::unique_ptr<DrivingEnv> env;
  std::vector<Route> routes;
  int env_town = -1;
  AutopilotConfig ap_config = c.autopilot;
  ap_config.perturbation.enabled = false;
  auto last_print = t0;
  auto progress = [&](bool force, int episode, const std::string& town) {
    if (o.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_print < std::chrono::seconds(2)) return;
    last_print = now;
    const double dt = std::chrono::duration<double>(now - t0).count();
    const double rate = dt > 0 ? (total - start_total) / dt : 0;
    std::fprintf(stderr, "collect: %lld/%lld frames (%.1f %%), episode %d %s, %.1f frames/s, ETA %s\n",
                 static_cast<long long>(total), static_cast<long long>(o.frames), 100.0 * total / o.frames, episode,
                 town.c_str(), rate, Duration(rate > 0 ? (o.frames - total) / rate : -1).c_str());
  };

  int episode = static_cast<int>(index.episodes.size());
  int run_episode = 0;
  while (total < o.frames) {
    const EpisodePlan plan = PlanEpisode(c, episode);
    const CollectTown& town = c.towns[plan.town];
    if (!env || env_town != plan.town) {
      env.reset();  // one libsumo simulation per process: close the old one first
      env = std::make_unique<DrivingEnv>(town.env);
      routes = town.plan_routes(env->traffic());
      if (routes.empty()) throw ConfigError(c.config_name, "routes", "town " + town.name + " has no route to drive");
      env_town = plan.town;
    }
    const Route& route = routes[plan.route_draw % routes.size()];
    WeatherConfig weather = town.env.weather;
    weather.preset = plan.weather;
    weather.dynamic = true;
    env->set_weather(weather);
    env->traffic().SetPopulation(plan.vehicles, plan.pedestrians);
    env->Reset(plan.episode_seed, route);
    Autopilot autopilot(ap_config);
    autopilot.Reset(plan.episode_seed);
    TriangularPerturbation perturbation(c.perturbation);
    perturbation.Reset(SplitMix64(plan.episode_seed ^ 0x7e57ab1eULL));

    EpisodeMeta meta = StartMeta(c, plan, *env, route);
    if (meta.bev_planes != bev::kNumPlanes)
      throw ConfigError(c.config_name, "observation", "the dataset stores the full 15-plane BEV",
                        "remove the observation: section");
    const std::string file = (fs::path(o.out_dir) / EpisodeFileName(episode)).string();
    EpisodeWriter writer(file, meta, c.writer);
    const long max_ticks = std::lround(c.max_episode_seconds / env->config().dt);
    DatasetFrame frame;
    std::string end;
    bool done = false;
    while (true) {
      const std::array<double, 2> expert = autopilot.Act(*env);
      const std::array<double, 2> applied = perturbation.Apply(expert, env->config().dt);
      FillFrame(*env, c.jpeg_quality, expert, applied, perturbation.active(), frame);
      writer.Append(frame);
      ++total;
      progress(false, episode, town.name);
      if (o.abort_episode == run_episode && writer.frames() >= o.abort_frame) {
        sum.aborted = true;
        break;
      }
      if (done) break;
      if (total >= o.frames) {
        meta.truncated = true;
        end = "truncated";
        break;
      }
      const StepResult r = env->Step(applied);
      if (r.terminated || r.truncated) {
        done = true;
        end = EpisodeEndName(r.info.end);
      } else if (env->world().tick >= max_ticks) {
        done = true;
        end = "max_length";
      }
    }
    if (sum.aborted) {
      total -= writer.frames();
      writer.Abandon();  // leaves the unfinished .tmp behind, as a crash would
      break;
    }
    meta.end = end;
    writer.Finish(meta);
    meta.frames = writer.frames();
    EpisodeReader check(file);  // what was written reads back (cheap: attributes and shapes)
    index.episodes.push_back(ToIndexEntry(check.meta()));
    index.complete = total >= o.frames;
    index.Save(index_path);
    ++episode;
    ++run_episode;
    ++sum.episodes_this_run;
    progress(true, episode - 1, town.name);
  }
  if (!sum.aborted) {
    index.complete = total >= o.frames;
    index.Save(index_path);
  }
  sum.frames = total;
  sum.frames_this_run = total - start_total;
  sum.episodes = static_cast<int>(index.episodes.size());
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.frames_per_second = sum.seconds > 0 ? sum.frames_this_run / sum.seconds : 0;
  sum.bytes = EpisodeBytes(o.out_dir, index);
  sum.complete = index.complete;
  return sum;
}

}  // namespace sd
