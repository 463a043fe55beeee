#include "experiments/render_cams.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/config_error.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/route_set.hpp"
#include "render/camera/camera_renderer.hpp"
#include "render/viz/color_bev.hpp"
#include "render/viz/video_writer.hpp"

namespace sd {

int RunRenderCams(const RenderCamsOptions& opt) {
  ExperimentConfig config = LoadExperimentConfig(opt.config_file);
  config.env.monitors = DefaultLeaderboardMonitors();
  for (auto& [key, source] : config.env.observation.sources) source = SourceKind::Gt;  // the full 15 planes
  config.env.cameras.enabled = true;
  if (!opt.detail.empty()) config.env.cameras.detail = ParseDetailLevel(opt.detail, "", "--detail");
  if (opt.weather == "dynamic") {
    config.env.weather.dynamic = true;
  } else if (!opt.weather.empty()) {
    WeatherPreset(opt.weather, "", "--weather");
    config.env.weather.preset = opt.weather;
  }
  DrivingEnv env(config.env);
  const std::vector<Route> routes = PlanRoutes(config, env.traffic());
  if (opt.route < 0 || opt.route >= static_cast<int>(routes.size()))
    throw ConfigError(opt.config_file, "--route",
                      "route index out of range (have " + std::to_string(routes.size()) + ")");
  const auto& cams = config.env.cameras.rig.cameras;
  std::vector<int> order(cams.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cams[a].yaw > cams[b].yaw; });

  VideoWriterOptions vo;
  vo.name = "cams";
  VideoWriter writer(opt.out_dir, vo);
  int frames = 0;
  const int s = std::max(1, opt.scale);
  const EpisodeResult r = RunAutopilotEpisode(
      env, config.autopilot, routes[opt.route], opt.seed, [&](const DrivingEnv& e, const Autopilot& ap) {
        if (frames >= opt.max_frames) return;
        const CameraImages& im = e.observation().cameras;
        const int w = im.width * s, h = im.height * s;
        const int bev_side = h;
        cv::Mat frame(h, w * im.count + bev_side, CV_8UC3, cv::Scalar(0, 0, 0));
        for (int slot = 0; slot < im.count; ++slot) {
          const int k = order[slot];
          const cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.rgb_of(k)));
          cv::Mat bgr, big;
          cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
          cv::resize(bgr, big, {w, h}, 0, 0, cv::INTER_NEAREST);
          big.copyTo(frame(cv::Rect(slot * w, 0, w, h)));
          cv::putText(frame, cams[k].name, {slot * w + 6, h - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {255, 255, 255}, 1,
                      cv::LINE_AA);
        }
        cv::Mat bev = ColorBev(e.observation().bev.data(), e.config().bev, 2), bev_small;
        cv::resize(bev, bev_small, {bev_side, bev_side}, 0, 0, cv::INTER_AREA);
        bev_small.copyTo(frame(cv::Rect(w * im.count, 0, bev_side, bev_side)));
        char text[160];
        std::snprintf(text, sizeof(text), "t %.1f s  v %.1f m/s  RC %.2f  %s", e.world().time(), e.world().ego.speed(),
                      e.monitor().route_completion(), ap.reason());
        cv::putText(frame, text, {8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
        writer.Write(frame);
        ++frames;
      });
  writer.Close();
  const CameraRenderer* cam = env.cameras();
  std::fprintf(stderr, "%s seed %d: DS %.3f RC %.3f (%s), %d frames -> %s (%s); scene %zu triangles, %s\n",
               r.route.c_str(), r.seed, r.score.driving_score, r.score.route_completion, r.end.c_str(), frames,
               opt.out_dir.c_str(), writer.video_path().c_str(), cam ? cam->stats().scene_triangles : 0,
               cam ? cam->gl_version().c_str() : "");
  return 0;
}

}  // namespace sd
