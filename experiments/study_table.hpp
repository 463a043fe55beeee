// The paper's table of a study (`table: {rows: agent, mean_over: [...], std_over: [...]}`): one
// row per agent with DS, RC and IS as the mean ± std over the values of the std_over axes (e.g.
// the training seeds ppo.seed), each value's number being the episode-weighted mean over its
// cells (every other axis, e.g. scenario.network: the mean over all the towns' episodes). A
// value counts once all its cells are done. std is the population std (ddof 0) over the values.
// With `paper:` the paper's numbers stand beside ours.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sd {

// The metrics of the table, in column order.
inline constexpr const char* kTableMetrics[] = {"driving_score", "route_completion", "infraction_score"};

// The rows from a study.json's cells, agents and `table`: [{agent, values, values_done,
// per_value: [{point, metrics}], metrics: {metric: {mean, std}}}] (metrics empty with no value done).
nlohmann::json StudyTableRows(const nlohmann::json& study);

// The table as markdown (a heading, what the numbers are, and the rows), "" without `table`.
std::string StudyTableMarkdown(const nlohmann::json& study);

}  // namespace sd
