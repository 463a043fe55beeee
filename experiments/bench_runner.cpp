#include "experiments/bench_runner.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/config_error.hpp"
#include "experiments/bench_learner.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/route_set.hpp"
#include "render/camera/camera_renderer.hpp"

namespace sd {
namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// What the privileged_env stage measured.
struct PrivilegedTimes {
  double env_s = 0, act_s = 0;              // s in DrivingEnv::Step, s in Autopilot::Act
  long actors = 0, vehicles = 0;            // actors (vehicles) in range, summed over the steps
  long population_v = 0, population_p = 0;  // vehicles, pedestrians in SUMO, summed every 100 steps
};

// What the camera_env stage measured.
struct CameraTimes {
  int steps = 0;
  double env_s = 0, render_s = 0;  // s in DrivingEnv::Step plus the rig, s in the rig alone
  double submitted = 0;            // triangles submitted, summed over the steps and cameras
};

// Every stage's result; steps_per_second is steps / s of each.
struct BenchTimes {
  int steps = 0;
  PrivilegedTimes privileged;
  int bev_steps = 0;
  double bev_s = 0;
  CameraTimes camera;
  double traffic_s = 0;
};

// The stages of `bench` on one env, its routes and the autopilot. The autopilot's episodes
// (privileged_env, then camera_env) follow one another through the routes and seeds 0, 1, ...
class BenchStages {
 public:
  BenchStages(const ExperimentConfig& config, int steps)
      : env_(config.env),
        routes_(PlanRoutes(config, env_.traffic())),
        autopilot_(config.autopilot),
        steps_(std::max(10, steps)) {}

  DrivingEnv& env() { return env_; }
  int steps() const { return steps_; }

  // privileged_env
  PrivilegedTimes TimePrivilegedEnv() {
    PrivilegedTimes t;
    ResetEpisode();
    for (int i = 0; i < steps_; ++i) {
      const auto a = Clock::now();
      const auto action = autopilot_.Act(env_);
      const auto b = Clock::now();
      const StepResult r = env_.Step(action);
      const auto c = Clock::now();
      t.act_s += Seconds(a, b);
      t.env_s += Seconds(b, c);
      t.actors += env_.world().actors.size();
      for (const Actor& x : env_.world().actors) t.vehicles += x.kind == ActorKind::Vehicle;
      if (i % 100 == 99) {
        int pv = 0, pp = 0;
        env_.traffic().Population(&pv, &pp);
        t.population_v += pv;
        t.population_p += pp;
      }
      if (r.terminated || r.truncated) ResetEpisode();
    }
    return t;
  }

  // bev_render: the observation of the current tick again (cache bypassed by a new tick id);
  // the seconds of `bev_steps` renders.
  double TimeBevRender(int bev_steps) {
    if (episode_seed_ == 0) ResetEpisode();
    std::vector<std::uint8_t> planes(15 * 192 * 192);
    TickContext ctx;
    ctx.map = &env_.map();
    ctx.route = &env_.route();
    ctx.world = &env_.world();
    ctx.route_index = env_.monitor().progress().index;
    const auto b0 = Clock::now();
    for (int i = 0; i < bev_steps; ++i) env_.bev().Render(ctx, planes.data());
    return Seconds(b0, Clock::now());
  }

  // camera_env: the privileged env plus the camera rig rendered every tick (what DrivingEnv
  // does in step 7 with cameras enabled), autopilot driving, a new episode first.
  CameraTimes TimeCameraEnv(CameraRenderer& cameras, CameraImages& images, int cam_steps) {
    CameraTimes t;
    t.steps = cam_steps;
    ResetEpisode();
    cameras.Render(env_.world(), images);  // first frame (shader compilation) not timed
    for (int i = 0; i < cam_steps; ++i) {
      const auto action = autopilot_.Act(env_);
      const auto b = Clock::now();
      const StepResult r = env_.Step(action);
      const auto c = Clock::now();
      cameras.Render(env_.world(), images);
      const auto d = Clock::now();
      t.env_s += Seconds(b, d);
      t.render_s += Seconds(c, d);
      for (std::size_t n : cameras.stats().submitted_triangles) t.submitted += static_cast<double>(n);
      if (r.terminated || r.truncated) ResetEpisode();
    }
    return t;
  }

  // traffic_only: SUMO alone, from a reset on the first route; its seconds.
  double TimeTrafficOnly() {
    TrafficSim& sim = env_.traffic();
    sim.Reset(1234, routes_[0], env_.world().ego);
    WorldState world = env_.world();
    const auto t0 = Clock::now();
    for (int i = 0; i < steps_; ++i) {
      sim.SetEgo(world.ego, 0);
      sim.Step();
      sim.Read(world);
    }
    return Seconds(t0, Clock::now());
  }

 private:
  void ResetEpisode() {
    autopilot_.Reset(episode_seed_);
    env_.Reset(episode_seed_++, routes_[route_k_++ % routes_.size()]);
  }

  DrivingEnv env_;
  const std::vector<Route> routes_;
  Autopilot autopilot_;
  const int steps_;
  std::size_t route_k_ = 0;
  int episode_seed_ = 0;
};

// The `cameras` entry of the JSON report.
nlohmann::json CamerasJson(const CameraTimes& t, const CameraConfig& cam_config, const CameraRenderer& cameras) {
  const int cam_steps = t.steps;
  const double cam_render_s = t.render_s;
  const int num_cams = static_cast<int>(cam_config.rig.cameras.size());
  return {{"count", num_cams},
          {"width", cam_config.rig.cameras.front().width},
          {"height", cam_config.rig.cameras.front().height},
          {"detail", ToString(cam_config.detail)},
          {"steps", cam_steps},
          {"scene_triangles", cameras.stats().scene_triangles},
          {"scene_chunks_resident", cameras.stats().scene_chunks},
          {"scene_chunks_built", cameras.stats().chunks_built},
          {"mean_submitted_triangles_per_camera", t.submitted / (static_cast<double>(cam_steps) * num_cams)},
          {"ms_per_rig_frame", 1e3 * cam_render_s / cam_steps},
          {"ms_per_camera", 1e3 * cam_render_s / cam_steps / num_cams},
          {"gl", cameras.gl_version()}};
}

// The env's size and traffic, as the privileged_env stage saw them.
nlohmann::json EnvJson(const ExperimentConfig& config, const RoadMap& map, const BenchTimes& t) {
  const int steps = t.steps;
  const PrivilegedTimes& p = t.privileged;
  int drivable = 0;
  for (const Lane& l : map.lanes) drivable += l.drivable && !l.internal;
  return {{"steps", steps},
          {"backend", config.env.traffic.backend},
          {"vehicles_target", config.env.traffic.vehicles},
          {"pedestrians_target", config.env.traffic.pedestrians},
          {"mean_vehicles_in_simulation", p.population_v / std::max(1.0, steps / 100.0)},
          {"mean_pedestrians_in_simulation", p.population_p / std::max(1.0, steps / 100.0)},
          {"mean_actors_in_range", static_cast<double>(p.actors) / steps},
          {"mean_vehicles_in_range", static_cast<double>(p.vehicles) / steps},
          {"network_lanes", drivable},
          {"network_extent_m", {map.bounds.max.x() - map.bounds.min.x(), map.bounds.max.y() - map.bounds.min.y()}}};
}

bool Has(const std::vector<std::string>& stages, const char* name) {
  return std::find(stages.begin(), stages.end(), name) != stages.end();
}

// The env stages that were asked for, run on one env; adds their rates to `rates` and their
// details to `out`.
void RunEnvStages(const BenchOptions& opt, const std::vector<std::string>& which, const ExperimentConfig& config,
                  nlohmann::json& rates, nlohmann::json& out) {
  BenchStages stages(config, opt.steps);
  BenchTimes t;
  t.steps = stages.steps();
  if (Has(which, "privileged_env")) {
    t.privileged = stages.TimePrivilegedEnv();
    out.update(EnvJson(config, stages.env().map(), t));
    rates["privileged_env"] = t.steps / t.privileged.env_s;
    rates["autopilot_act"] = t.steps / t.privileged.act_s;
  }
  if (Has(which, "bev_render")) {
    t.bev_steps = std::min(t.steps, 1000);
    rates["bev_render"] = t.bev_steps / stages.TimeBevRender(t.bev_steps);
  }
  if (Has(which, "camera_env")) {
    CameraConfig cam_config = config.env.cameras;
    cam_config.enabled = true;
    cam_config.every_ticks = 1;
    CameraRenderer cameras(stages.env().map(), cam_config);
    CameraImages images;
    t.camera = stages.TimeCameraEnv(cameras, images, std::min(t.steps, 2000));
    rates["camera_env"] = t.camera.steps / t.camera.env_s;
    rates["camera_render"] = t.camera.steps / t.camera.render_s;
    out["cameras"] = CamerasJson(t.camera, cam_config, cameras);
  }
  if (Has(which, "traffic_only")) rates["traffic_only"] = t.steps / stages.TimeTrafficOnly();
}

// The learner stage at the observation shape of the config's env; adds its rate and details.
void RunLearnerStage(const BenchOptions& opt, const ExperimentConfig& config, nlohmann::json& rates,
                     nlohmann::json& out) {
  PolicyShape shape;
  {
    const DrivingEnv env(config.env);
    const Observation& obs = env.observation();
    shape = {obs.channels,
             obs.height,
             obs.width,
             static_cast<int>(obs.measurements.size()),
             2,
             config.ppo.init_concentration};
  }
  const LearnerBenchResult r = TimeLearner(shape, config.ppo, opt.minibatches);
  rates["learner"] = r.samples_per_second;
  rates["learner_act"] = TimeLearnerAct(shape, config.ppo, 200);
  out["learner"] = {{"shape", shape.Describe()},    {"batch_size", r.batch}, {"threads", r.threads},
                    {"minibatches", r.minibatches}, {"seconds", r.seconds},  {"act_batch", config.ppo.n_envs}};
}

// The one-line text report: every rate, then the peak RSS.
void PrintBenchLine(const nlohmann::json& rates, const rusage& usage) {
  std::string line;
  for (const auto& [name, rate] : rates.items()) {
    char b[96];
    std::snprintf(b, sizeof(b), "%s%s %.0f", line.empty() ? "" : ", ", name.c_str(), rate.get<double>());
    line += b;
  }
  std::printf("%s steps/s (learner: samples/s); peak RSS %.0f MB\n", line.c_str(), usage.ru_maxrss / 1024.0);
}

}  // namespace

int RunBench(const BenchOptions& opt) {
  const std::vector<std::string>& which = opt.stages.empty() ? kDefaultBenchStages : opt.stages;
  for (const std::string& s : which)
    if (!Has(kBenchStages, s.c_str()))
      throw ConfigError("", "--stages", "'" + s + "' is not a bench stage",
                        "use privileged_env, bev_render, camera_env, traffic_only or learner");
  ExperimentConfig config = LoadExperimentConfig(opt.config_file);
  config.env.monitors = DefaultLeaderboardMonitors();
  nlohmann::json rates = nlohmann::json::object();
  nlohmann::json out = {{"config", config.name},
                        {"config_file", opt.config_file},
                        {"network", config.network},
                        {"cores", std::thread::hardware_concurrency()}};
  if (std::any_of(which.begin(), which.end(), [](const std::string& s) { return s != "learner"; }))
    RunEnvStages(opt, which, config, rates, out);
  if (Has(which, "learner")) RunLearnerStage(opt, config, rates, out);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  out["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
  out["steps_per_second"] = rates;
  if (opt.json) {
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    PrintBenchLine(rates, usage);
  }
  return 0;
}

}  // namespace sd
