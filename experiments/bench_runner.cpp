#include "experiments/bench_runner.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "experiments/experiment_config.hpp"
#include "experiments/route_set.hpp"
#include "render/camera/camera_renderer.hpp"

namespace sd {
namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

int RunBench(const BenchOptions& opt) {
  ExperimentConfig config = LoadExperimentConfig(opt.config_file);
  config.env.monitors = DefaultLeaderboardMonitors();
  DrivingEnv env(config.env);
  const std::vector<Route> routes = PlanRoutes(config, env.traffic());
  Autopilot autopilot(config.autopilot);
  const int steps = std::max(10, opt.steps);

  // privileged_env
  std::size_t route_k = 0;
  int episode_seed = 0;
  auto reset = [&] {
    autopilot.Reset(episode_seed);
    env.Reset(episode_seed++, routes[route_k++ % routes.size()]);
  };
  reset();
  double env_s = 0, act_s = 0;
  long actors = 0, vehicles = 0, population_v = 0, population_p = 0;
  for (int i = 0; i < steps; ++i) {
    const auto a = Clock::now();
    const auto action = autopilot.Act(env);
    const auto b = Clock::now();
    const StepResult r = env.Step(action);
    const auto c = Clock::now();
    act_s += Seconds(a, b);
    env_s += Seconds(b, c);
    actors += env.world().actors.size();
    for (const Actor& x : env.world().actors) vehicles += x.kind == ActorKind::Vehicle;
    if (i % 100 == 99) {
      int pv = 0, pp = 0;
      env.traffic().Population(&pv, &pp);
      population_v += pv;
      population_p += pp;
    }
    if (r.terminated || r.truncated) reset();
  }

  // bev_render: the observation of the current tick again (cache bypassed by a new tick id).
  const int bev_steps = std::min(steps, 1000);
  std::vector<std::uint8_t> planes(15 * 192 * 192);
  TickContext ctx;
  ctx.map = &env.map();
  ctx.route = &env.route();
  ctx.world = &env.world();
  ctx.route_index = env.monitor().progress().index;
  const auto b0 = Clock::now();
  for (int i = 0; i < bev_steps; ++i) env.bev().Render(ctx, planes.data());
  const double bev_s = Seconds(b0, Clock::now());

  // camera_env: the privileged env plus the camera rig rendered every tick (what DrivingEnv
  // does in step 7 with cameras enabled), autopilot driving.
  CameraConfig cam_config = config.env.cameras;
  cam_config.enabled = true;
  cam_config.every_ticks = 1;
  CameraRenderer cameras(env.map(), cam_config);
  CameraImages images;
  const int cam_steps = std::min(steps, 2000);
  reset();
  cameras.Render(env.world(), images);  // first frame (shader compilation) not timed
  double cam_env_s = 0, cam_render_s = 0;
  double submitted = 0;
  for (int i = 0; i < cam_steps; ++i) {
    const auto action = autopilot.Act(env);
    const auto b = Clock::now();
    const StepResult r = env.Step(action);
    const auto c = Clock::now();
    cameras.Render(env.world(), images);
    const auto d = Clock::now();
    cam_env_s += Seconds(b, d);
    cam_render_s += Seconds(c, d);
    for (std::size_t n : cameras.stats().submitted_triangles) submitted += static_cast<double>(n);
    if (r.terminated || r.truncated) reset();
  }
  const int num_cams = static_cast<int>(cam_config.rig.cameras.size());

  // traffic_only
  TrafficSim& sim = env.traffic();
  sim.Reset(1234, routes[0], env.world().ego);
  WorldState world = env.world();
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    sim.SetEgo(world.ego, 0);
    sim.Step();
    sim.Read(world);
  }
  const double traffic_s = Seconds(t0, Clock::now());

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  int drivable = 0;
  for (const Lane& l : env.map().lanes) drivable += l.drivable && !l.internal;
  nlohmann::json out = {
      {"config", config.name},
      {"config_file", opt.config_file},
      {"network", config.network},
      {"cores", std::thread::hardware_concurrency()},
      {"steps", steps},
      {"backend", config.env.traffic.backend},
      {"vehicles_target", config.env.traffic.vehicles},
      {"pedestrians_target", config.env.traffic.pedestrians},
      {"mean_vehicles_in_simulation", population_v / std::max(1.0, steps / 100.0)},
      {"mean_pedestrians_in_simulation", population_p / std::max(1.0, steps / 100.0)},
      {"mean_actors_in_range", static_cast<double>(actors) / steps},
      {"mean_vehicles_in_range", static_cast<double>(vehicles) / steps},
      {"network_lanes", drivable},
      {"network_extent_m",
       {env.map().bounds.max.x() - env.map().bounds.min.x(), env.map().bounds.max.y() - env.map().bounds.min.y()}},
      {"peak_rss_mb", usage.ru_maxrss / 1024.0},
      {"steps_per_second",
       {{"privileged_env", steps / env_s},
        {"traffic_only", steps / traffic_s},
        {"bev_render", bev_steps / bev_s},
        {"autopilot_act", steps / act_s},
        {"camera_env", cam_steps / cam_env_s},
        {"camera_render", cam_steps / cam_render_s}}},
      {"cameras",
       {{"count", num_cams},
        {"width", cam_config.rig.cameras.front().width},
        {"height", cam_config.rig.cameras.front().height},
        {"detail", ToString(cam_config.detail)},
        {"steps", cam_steps},
        {"scene_triangles", cameras.stats().scene_triangles},
        {"mean_submitted_triangles_per_camera", submitted / (static_cast<double>(cam_steps) * num_cams)},
        {"ms_per_rig_frame", 1e3 * cam_render_s / cam_steps},
        {"ms_per_camera", 1e3 * cam_render_s / cam_steps / num_cams},
        {"gl", cameras.gl_version()}}}};
  if (opt.json) {
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf(
        "privileged_env %.0f steps/s, camera_env %.0f, traffic_only %.0f, bev_render %.0f, autopilot %.0f; "
        "%.2f ms per camera; peak RSS %.0f MB\n",
        steps / env_s, cam_steps / cam_env_s, steps / traffic_s, bev_steps / bev_s, steps / act_s,
        1e3 * cam_render_s / cam_steps / num_cams, usage.ru_maxrss / 1024.0);
  }
  return 0;
}

}  // namespace sd
