#include "perception/perception_task_factory.hpp"

#include "core/config_error.hpp"
#include "perception/bev_segmentation.hpp"
#include "perception/route_generator.hpp"
#include "perception/stop_classifier.hpp"

namespace sd {

const std::vector<std::string>& PerceptionModelTypes() {
  static const std::vector<std::string> types = {"bev", "route", "stop"};
  return types;
}

std::unique_ptr<PerceptionTask> MakePerceptionTask(const std::string& model_type, const nlohmann::json& config,
                                                   const std::string& source) {
  if (model_type == "bev") return MakeBevTask(config, source);
  if (model_type == "route") return MakeRouteTask(config, source);
  if (model_type == "stop") return MakeStopTask(config, source);
  throw ConfigError(source, "--model", "unknown model '" + model_type + "'", "use bev, route or stop");
}

}  // namespace sd
