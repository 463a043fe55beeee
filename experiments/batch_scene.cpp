#include "experiments/batch_scene.hpp"

#include "experiments/agent_factory.hpp"
#include "experiments/route_set.hpp"

namespace sd {

std::unique_ptr<BatchScene> MakeBatchScene(const std::string& config_file, const std::string& agent) {
  auto scene = std::make_unique<BatchScene>();
  scene->config = LoadExperimentConfig(config_file);
  scene->agent = MakeAgent(agent, scene->config);
  // Batch evaluation always uses the leaderboard's terminations.
  scene->config.env.monitors = DefaultLeaderboardMonitors();
  scene->env = std::make_unique<DrivingEnv>(scene->config.env);
  scene->routes = PlanRoutes(scene->config, scene->env->traffic());
  return scene;
}

}  // namespace sd
