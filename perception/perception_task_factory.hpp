// MakePerceptionTask: builds a predictor's task by model type ("bev", "route", "stop") from its
// config object (the YAML `model:` section as JSON, or the copy stored in a checkpoint).
// `source` names where the config came from, for error messages.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sd {

class PerceptionTask;

const std::vector<std::string>& PerceptionModelTypes();
std::unique_ptr<PerceptionTask> MakePerceptionTask(const std::string& model_type, const nlohmann::json& config,
                                                   const std::string& source);

}  // namespace sd
