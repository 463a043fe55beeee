// The PNGs of a study's `table:` (experiments/study_table.hpp), drawn with OpenCV as
// experiments/study_plots.cpp draws its plots: table_driving_score.png, the DS of each row as
// a bar (mean over the std_over values) with its ± std as an error bar and the paper's DS as a
// black tick where `paper:` gives a number; learning_curves.png, the episode return against
// env steps (train_log.csv) of every row that trains, one line per row, from the training of
// its first std_over value (the first training seed). Written atomically.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sd {

// Draws them into `out_dir` (the study's OUT, whose trainings/ hold the logs); their file
// names. None without `table:`; no learning curves when no row trains.
std::vector<std::string> WriteStudyTablePlots(const std::string& out_dir, const nlohmann::json& study);

// The (env_steps, episode_return) pairs of a train_log.csv; empty when it cannot be read.
std::vector<std::pair<double, double>> ReadLearningCurve(const std::string& csv);

}  // namespace sd
