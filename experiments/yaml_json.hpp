// YamlToJson: a YAML subtree as JSON (maps, sequences; scalars as integer, number, bool or
// string, in that order of preference), so model configs read by perception/ (which knows no
// YAML) keep their types.
#pragma once

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

namespace sd {

nlohmann::json YamlToJson(const YAML::Node& node);

}  // namespace sd
