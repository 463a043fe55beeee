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

// Whether `dir` holds an episode file (finished or not).
bool HasEpisodeFiles(const std::string& dir) {
  bool has_episodes = false;
  for (const auto& entry : fs::directory_iterator(dir))
    has_episodes = has_episodes || entry.path().filename().string().starts_with("episode_");
  return has_episodes;
}

// Throws ConfigError naming the difference unless the folder's index `old` was collected with
// `c`'s seed and the config of `index` (this collection's).
void CheckResumable(const std::string& index_path, const DatasetIndex& old, const DatasetIndex& index,
                    const CollectConfig& c) {
  if (old.seed != c.seed)
    throw ConfigError(
        index_path, "seed",
        "the dataset was collected with seed " + std::to_string(old.seed) + ", not " + std::to_string(c.seed),
        "resume with --seed " + std::to_string(old.seed) + " or choose another --out");
  if (old.config_hash != index.config_hash)
    throw ConfigError(
        index_path, "config_hash",
        "the dataset was collected with another config (" + old.config_name + ", hash " + old.config_hash + ")",
        "resume with the same config file and driver (--agent), or choose another --out");
}

// One run of CollectDataset: the index it extends, the frame counts, the env of the town being
// driven and the progress line. Episodes are collected in order until the target size.
class Collection {
 public:
  Collection(const CollectConfig& c, const CollectOptions& o)
      : c_(c), o_(o), t0_(std::chrono::steady_clock::now()), last_print_(t0_) {
    ap_config_ = c.autopilot;
    ap_config_.perturbation.enabled = false;
  }

  // Creates the folder and sets up the index: a new one, or on --resume the folder's, brought
  // to the episodes really on disk.
  void OpenIndex() {
    CreateFolder();
    index_path_ = (fs::path(o_.out_dir) / "index.json").string();
    index_ = NewIndex();
    const bool has_index = fs::exists(index_path_);
    const bool has_episodes = HasEpisodeFiles(o_.out_dir);
    if ((has_index || has_episodes) && !o_.resume)
      throw ConfigError(o_.out_dir, "--out", "the folder already holds a dataset",
                        "pass --resume to continue it, or choose another --out");
    if (has_index && o_.resume) index_.episodes = LoadOldIndex().episodes;
    if (o_.resume) ReconcileDatasetIndex(o_.out_dir, index_, o_.quiet);
    index_.target_frames = o_.frames;
  }

  // Collects episodes until the dataset has o.frames frames (or the test hook fires).
  CollectSummary Run() {
    total_ = index_.frames();
    start_total_ = total_;
    int episode = static_cast<int>(index_.episodes.size());
    int run_episode = 0;
    while (total_ < o_.frames) {
      if (!CollectEpisode(episode, run_episode)) break;
      ++episode;
      ++run_episode;
    }
    if (!sum_.aborted) {
      index_.complete = total_ >= o_.frames;
      index_.Save(index_path_);
    }
    return Summary();
  }

 private:
  void CreateFolder() const {
    std::error_code ec;
    fs::create_directories(o_.out_dir, ec);
    if (ec || !fs::is_directory(o_.out_dir))
      throw ConfigError(o_.out_dir, "--out", "cannot create the dataset folder (" + ec.message() + ")",
                        "choose a writable --out");
  }

  // The index of this collection, with no episode yet.
  DatasetIndex NewIndex() const {
    DatasetIndex index;
    index.config_name = c_.config_name;
    index.config_hash = TextHash(c_.config_text);
    index.seed = c_.seed;
    index.validation_every = c_.validation_every;
    index.dt = c_.towns.front().env.dt;
    for (const auto& t : c_.towns) index.towns.push_back(t.name);
    return index;
  }

  // The folder's index, checked to be of this collection (ConfigError when it cannot be resumed).
  DatasetIndex LoadOldIndex() const {
    DatasetIndex old;
    try {
      old = DatasetIndex::Load(index_path_);
    } catch (const DatasetError& e) {
      throw ConfigError(index_path_, "", std::string("cannot resume: ") + e.what(), "delete the folder to start over");
    }
    CheckResumable(index_path_, old, index_, c_);
    return old;
  }

  // Drives episode `episode` (this run's `run_episode`-th) into its file and adds it to the
  // index; false when the test hook aborted it (its .tmp left behind).
  bool CollectEpisode(int episode, int run_episode) {
    const EpisodePlan plan = PlanEpisode(c_, episode);
    const CollectTown& town = c_.towns[plan.town];
    const Route& route = StartEpisode(plan, town);
    Autopilot autopilot(ap_config_);
    autopilot.Reset(plan.episode_seed);
    if (c_.driver) c_.driver->Reset(plan.episode_seed);
    TriangularPerturbation perturbation(c_.perturbation);
    perturbation.Reset(SplitMix64(plan.episode_seed ^ 0x7e57ab1eULL));

    EpisodeMeta meta = StartMeta(c_, plan, *env_, route);
    if (meta.bev_planes != bev::kNumPlanes)
      throw ConfigError(c_.config_name, "observation", "the dataset stores the full 15-plane BEV",
                        "remove the observation: section");
    const std::string file = (fs::path(o_.out_dir) / EpisodeFileName(episode)).string();
    EpisodeWriter writer(file, meta, c_.writer);
    Drive(episode, run_episode, town.name, autopilot, perturbation, writer, meta);
    if (sum_.aborted) {
      total_ -= writer.frames();
      writer.Abandon();  // leaves the unfinished .tmp behind, as a crash would
      return false;
    }
    writer.Finish(meta);
    meta.frames = writer.frames();
    EpisodeReader check(file);  // what was written reads back (cheap: attributes and shapes)
    index_.episodes.push_back(ToIndexEntry(check.meta()));
    index_.complete = total_ >= o_.frames;
    index_.Save(index_path_);
    ++sum_.episodes_this_run;
    Progress(true, episode, town.name);
    return true;
  }

  // The env of `plan`'s town (a new one when the town changes), reset for the episode: its
  // route drawn, weather and population set. Returns the route.
  const Route& StartEpisode(const EpisodePlan& plan, const CollectTown& town) {
    if (!env_ || env_town_ != plan.town) {
      env_.reset();  // one libsumo simulation per process: close the old one first
      env_ = std::make_unique<DrivingEnv>(town.env);
      routes_ = town.plan_routes(env_->traffic());
      if (routes_.empty()) throw ConfigError(c_.config_name, "routes", "town " + town.name + " has no route to drive");
      env_town_ = plan.town;
    }
    const Route& route = routes_[plan.route_draw % routes_.size()];
    WeatherConfig weather = town.env.weather;
    weather.preset = plan.weather;
    weather.dynamic = true;
    env_->set_weather(weather);
    env_->traffic().SetPopulation(plan.vehicles, plan.pedestrians);
    env_->Reset(plan.episode_seed, route);
    return route;
  }

  // Records one frame per tick (the last one after the episode's end) until the episode ends
  // (meta.end), the dataset is full (meta.truncated) or the test hook fires (sum_.aborted).
  void Drive(int episode, int run_episode, const std::string& town, Autopilot& autopilot,
             TriangularPerturbation& perturbation, EpisodeWriter& writer, EpisodeMeta& meta) {
    const long max_ticks = std::lround(c_.max_episode_seconds / env_->config().dt);
    DatasetFrame frame;
    std::string end;
    bool done = false;
    while (true) {
      const std::array<double, 2> expert = autopilot.Act(*env_);
      const std::array<double, 2> applied =
          c_.driver ? c_.driver->Act(*env_) : perturbation.Apply(expert, env_->config().dt);
      FillFrame(*env_, c_.jpeg_quality, expert, applied, c_.driver ? PerturbationKind::None : perturbation.active(),
                frame);
      writer.Append(frame);
      ++total_;
      Progress(false, episode, town);
      if ((o_.abort_episode == run_episode && writer.frames() >= o_.abort_frame) ||
          (o_.stop_requested && o_.stop_requested())) {
        sum_.aborted = true;
        break;
      }
      if (done) break;
      if (total_ >= o_.frames) {
        meta.truncated = true;
        end = "truncated";
        break;
      }
      const StepResult r = env_->Step(applied);
      if (r.terminated || r.truncated) {
        done = true;
        end = EpisodeEndName(r.info.end);
      } else if (env_->world().tick >= max_ticks) {
        done = true;
        end = "max_length";
      }
    }
    meta.end = end;
  }

  // The progress line on stderr (at most every 2 s unless `force`; never when quiet).
  void Progress(bool force, int episode, const std::string& town) {
    if (o_.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_print_ < std::chrono::seconds(2)) return;
    last_print_ = now;
    const double dt = std::chrono::duration<double>(now - t0_).count();
    const double rate = dt > 0 ? (total_ - start_total_) / dt : 0;
    std::fprintf(stderr, "collect: %lld/%lld frames (%.1f %%), episode %d %s, %.1f frames/s, ETA %s\n",
                 static_cast<long long>(total_), static_cast<long long>(o_.frames), 100.0 * total_ / o_.frames, episode,
                 town.c_str(), rate, Duration(rate > 0 ? (o_.frames - total_) / rate : -1).c_str());
  }

  CollectSummary Summary() {
    sum_.frames = total_;
    sum_.frames_this_run = total_ - start_total_;
    sum_.episodes = static_cast<int>(index_.episodes.size());
    sum_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    sum_.frames_per_second = sum_.seconds > 0 ? sum_.frames_this_run / sum_.seconds : 0;
    sum_.bytes = EpisodeBytes(o_.out_dir, index_);
    sum_.complete = index_.complete;
    return sum_;
  }

  const CollectConfig& c_;
  const CollectOptions& o_;
  const std::chrono::steady_clock::time_point t0_;
  std::chrono::steady_clock::time_point last_print_;
  AutopilotConfig ap_config_;  // the collector's: its own perturbation off
  std::string index_path_;
  DatasetIndex index_;
  CollectSummary sum_;
  std::int64_t total_ = 0, start_total_ = 0;  // frames in the dataset now / when this run started
  std::unique_ptr<DrivingEnv> env_;
  std::vector<Route> routes_;  // of env_'s town
  int env_town_ = -1;
};

}  // namespace

CollectSummary CollectDataset(const CollectConfig& c, const CollectOptions& o) {
  ValidateConfig(c, o);
  Collection collection(c, o);
  collection.OpenIndex();
  return collection.Run();
}

}  // namespace sd
