// The experiment config of each study cell: the base config with the cell's axis values set at
// their key paths, the agent's observation overrides merged in and the study's seeds, every
// relative path made absolute (base paths against the base's folder, axis values against the
// study file's), so the derived config.yaml can live in the cell's own folder. Each value is
// checked by the experiment config reader itself (ReadExperimentConfig + RejectUnused) before
// anything runs; a rejected one is a ConfigError naming the study file and the axis. The scoring
// config also gets the study's score_set: and score_axes: values; the training config of a
// training row (or of the row a `from:` agent names) gets neither, so cells that differ only in
// them derive one training config (experiments/study_training.hpp shares it).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "experiments/study_config.hpp"
#include "experiments/study_grid.hpp"

namespace sd {

struct PreparedCell {
  StudyCell cell;
  YAML::Node config;        // the batch config of the cell
  YAML::Node train_config;  // the `sumodrive train` config of a training row (null otherwise)
  std::string trainer;      // the training row whose config it is (the agent, or its `from:`)
  bool trains() const { return train_config.IsMap(); }
};

// Sets `value` at the dotted `key` path of `root`, creating sections; ConfigError naming
// `file` and `study_key` when the path runs through a value that is not a section.
void SetKeyPath(YAML::Node root, const std::string& key, const YAML::Node& value, const std::string& file,
                const std::string& study_key);

// The path-valued keys of an experiment config (network, routes_file, observation.models.*)
// that are relative, made absolute against `dir`.
void MakePathsAbsolute(YAML::Node config, const std::string& dir);

// Derives and checks every cell's configs (see the file comment).
std::vector<PreparedCell> PrepareStudyCells(const StudyConfig& study);

}  // namespace sd
