#include "perception/perception_task_factory.hpp"

#include "core/config_error.hpp"
#include "perception/bev_segmentation.hpp"

namespace sd {

const std::vector<std::string>& PerceptionModelTypes() {
  static const std::vector<std::string> types = {"bev", "route", "stop"};
  return types;
}

std::unique_ptr<PerceptionTask> MakePerceptionTask(const std::string& model_type, const nlohmann::json& config,
                                                   const std::string& source) {
  if (model_type == "bev") return MakeBevTask(config, source);
  throw ConfigError(source, "--model", "unknown model '" + model_type + "'", "use bev, route or stop");
}

}  // namespace sd
