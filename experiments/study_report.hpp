// What a study has finished, as OUT/study.json and OUT/study.md: the study's axes, agents and
// fingerprint, and per cell its agent, axis point, status, exit status of its batch and the
// numbers of its summary.json `aggregate` object (whatever keys it has: {mean, std} objects
// become a metric with its std, other numbers are flattened as key.sub). study.md has one table
// per agent (rows = axis points) and the PNGs of experiments/study_plots.hpp.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/study_cell_config.hpp"
#include "experiments/study_config.hpp"

namespace sd {

enum class CellStatus { kPending, kRunning, kDone, kFailed, kInterrupted };

struct CellState {
  CellStatus status = CellStatus::kPending;
  int exit = -1;               // exit status of the cell's last step (-1 none; 128+n killed by signal n)
  double wall_seconds = 0;     // s, of the last run of the cell
  nlohmann::json metrics;      // {name: number} from the batch's summary.json aggregate
  nlohmann::json metrics_std;  // {name: std over seeds} for the metrics that have one
  nlohmann::json training;     // the training it scores (experiments/study_training.hpp), or null
};

const char* CellStatusName(CellStatus s);

// True when `summary` (a batch summary.json) holds all its planned episodes and an aggregate.
bool SummaryComplete(const nlohmann::json& summary);

// Fills state.metrics and state.metrics_std from a summary.json's `aggregate`.
void ReadCellMetrics(const nlohmann::json& summary, CellState& state);

// The whole study.json; `run` holds the timing fields ({"started", "wall_seconds"}).
nlohmann::json StudyJson(const StudyConfig& study, const std::vector<PreparedCell>& cells,
                         const std::vector<CellState>& states, const std::string& fingerprint,
                         const nlohmann::json& run);

// study.md from a study.json; `images` are the PNG file names (in the same folder) to show.
std::string StudyMarkdown(const nlohmann::json& study, const std::vector<std::string>& images);

// Writes OUT/study.json, the plots and OUT/study.md, each atomically.
void WriteStudyReport(const std::string& out_dir, const nlohmann::json& study);

}  // namespace sd
