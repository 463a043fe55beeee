#include "experiments/render_bev.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/config_error.hpp"
#include "experiments/agent_factory.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/route_set.hpp"
#include "render/viz/color_bev.hpp"
#include "render/viz/video_writer.hpp"

namespace sd {

int RunRenderBev(const RenderBevOptions& opt) {
  ExperimentConfig config = LoadExperimentConfig(opt.config_file);
  config.env.monitors = DefaultLeaderboardMonitors();
  std::unique_ptr<Agent> agent = MakeAgent(opt.agent, config);
  // The colour picture needs all 15 planes; a policy trained on fewer cannot be shown here.
  for (auto& [key, source] : config.env.observation.sources)
    if (source != SourceKind::Gt)
      throw ConfigError(opt.config_file, std::string("observation.") + ChannelKeyName(key),
                        "render-bev draws the full gt BEV", "use gt sources");
  DrivingEnv env(config.env);
  const std::vector<Route> routes = PlanRoutes(config, env.traffic());
  if (opt.route < 0 || opt.route >= static_cast<int>(routes.size()))
    throw ConfigError(opt.config_file, "--route",
                      "route index out of range (have " + std::to_string(routes.size()) + ")");
  VideoWriterOptions vo;
  vo.name = "bev";
  VideoWriter writer(opt.out_dir, vo);
  int frames = 0;
  const EpisodeResult r =
      RunEpisode(env, *agent, routes[opt.route], opt.seed, [&](const DrivingEnv& e, const Agent& a) {
        const auto* ap = dynamic_cast<const Autopilot*>(&a);
        if (frames >= opt.max_frames) return;
        cv::Mat img = ColorBev(e.observation().bev.data(), e.config().bev, opt.scale);
        char text[128];
        std::snprintf(text, sizeof(text), "t %.1f s  v %.1f m/s  RC %.2f  %s", e.world().time(), e.world().ego.speed(),
                      e.monitor().route_completion(), ap ? ap->reason() : "policy");
        cv::putText(img, text, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
        writer.Write(img);
        ++frames;
      });
  writer.Close();
  std::fprintf(stderr, "%s seed %d: DS %.3f RC %.3f (%s), %d frames -> %s (%s)\n", r.route.c_str(), r.seed,
               r.score.driving_score, r.score.route_completion, r.end.c_str(), frames, opt.out_dir.c_str(),
               writer.video_path().c_str());
  return 0;
}

}  // namespace sd
