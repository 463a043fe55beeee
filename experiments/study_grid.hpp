// The cells of a study: every agent x every point of the axes (the cross product of the axis
// groups; a zip group contributes its values together). Each cell has a stable, readable name
// ([grid__]agent__key=value__...) that is also its folder name under OUT/cells/.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "experiments/study_config.hpp"

namespace sd {

// One point of the axes: (key path, value) for every axis, in the study file's order.
using AxisPoint = std::vector<std::pair<std::string, YAML::Node>>;

struct StudyCell {
  std::string name;   // folder-safe: [A-Za-z0-9._=-] and '_'
  std::size_t agent;  // index into StudyConfig::agents
  AxisPoint point;
  std::size_t grid = 0;  // index into StudyGrids(study)
};

// The cross product of the groups, first group slowest; one empty point when there are none.
std::vector<AxisPoint> ExpandAxes(const std::vector<StudyAxisGroup>& groups);

// Per grid (in order; a named grid's cells start with <grid>__), every agent of the grid x every
// point of its axes, agent slowest. ConfigError naming the study file when two cells
// would get one name (values that differ only in characters a folder name cannot hold).
std::vector<StudyCell> ExpandStudy(const StudyConfig& study);

// A value as written (scalars as is, lists and maps in YAML flow style).
std::string AxisValueText(const YAML::Node& value);

// `text` with every character outside [A-Za-z0-9._=-] replaced by '_'.
std::string SanitizeName(const std::string& text);

}  // namespace sd
