// The trainings of a study: cells whose derived training configs are identical (they differ
// only in score_set: / score_axes: values, or are `from:` agents of a training row) share one
// training, run once into OUT/trainings/<name>/ (train_config.yaml, train/, train.log and, once
// `sumodrive train` exited 0, done.json). A training is named
// <training row>[__<axis>=<value>...]__<config hash, 8 hex digits> from its training axes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/study_cell_config.hpp"

namespace sd {

struct StudyTraining {
  std::string name;                // folder name under OUT/trainings/
  std::string hash;                // StableHash of the training config as canonical JSON (16 hex)
  YAML::Node config;               // the `sumodrive train` config
  std::vector<std::size_t> cells;  // the cells scoring it, in study order
};

// The distinct trainings of `cells` (in order of first use) and, per cell, the index of its
// training (-1 for a cell that trains nothing).
struct StudyTrainingPlan {
  std::vector<StudyTraining> trainings;
  std::vector<int> of_cell;
};
StudyTrainingPlan PlanTrainings(const StudyConfig& study, const std::vector<PreparedCell>& cells);

// OUT/trainings/<name>.
std::filesystem::path TrainingDir(const std::string& out_dir, const StudyTraining& t);

// done.json of a finished training ({exit, config_hash, steps, wall_seconds, checkpoint}), or
// null when the training has not finished with exit 0 (or was made from another config).
nlohmann::json ReadTrainingDone(const std::string& out_dir, const StudyTraining& t);

// Writes done.json after `sumodrive train` exited 0: the env steps of train_log.csv's last row
// and the checkpoint the cells score (train/best.pt, else train/last.pt, relative to the folder).
nlohmann::json WriteTrainingDone(const std::string& out_dir, const StudyTraining& t, double wall_seconds);

// The training record of a cell in study.json: {name, path (relative to OUT), config_hash,
// status (done|pending), steps, wall_seconds}.
nlohmann::json TrainingRecord(const StudyTraining& t, const nlohmann::json& done);

}  // namespace sd
