#include "experiments/batch_scene.hpp"

#include <stdexcept>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/agent_factory.hpp"
#include "experiments/route_set.hpp"

namespace sd {
namespace {

// Builds the env and plans the routes of `scene`, and makes SUMO load the network now (it
// starts lazily) so that a network it refuses is found before any episode. SUMO's refusal (a
// vehicle class or feature SUMO 1.15 does not know) is its ProcessError, whose text is only
// "Process Error" (SUMO prints the reason to stderr): bad input, a ConfigError naming the
// network. Our own errors pass unchanged.
void BuildEnvAndRoutes(BatchScene& scene) {
  try {
    scene.env = std::make_unique<DrivingEnv>(scene.config.env);
    scene.routes = PlanRoutes(scene.config, scene.env->traffic(), &scene.config.route_check);
    if (!scene.routes.empty() && !scene.routes.front().edges.empty()) {
      const std::string& edge = scene.routes.front().edges.front();
      scene.env->traffic().FindRoute(edge, edge);
    }
  } catch (const ConfigError&) {
    throw;
  } catch (const RuntimeFailure&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ConfigError(scene.config.network, "network", std::string("SUMO could not load it: ") + e.what(),
                      "SUMO's reason is printed above; check the file with `sumo -n FILE`");
  }
}

}  // namespace

std::unique_ptr<BatchScene> MakeBatchScene(const std::string& config_file, const std::string& agent) {
  auto scene = std::make_unique<BatchScene>();
  scene->config = LoadExperimentConfig(config_file);
  scene->agent = MakeAgent(agent, scene->config);
  // Batch evaluation always uses the leaderboard's terminations.
  scene->config.env.monitors = DefaultLeaderboardMonitors();
  BuildEnvAndRoutes(*scene);
  return scene;
}

}  // namespace sd
