// StudyConfig: a `sumodrive study` file as read: the base experiment config, fixed overrides
// (`set:`), the axes (config key
// paths with lists of values; crossed, or zipped in `zip:` groups), optional sub-grids
// (`grids:`, each with its own set, axes, agents and seeds), the agents (autopilot, ppo:CKPT
// or a training config, each with optional observation overrides), the episode seeds and the
// plots of study.md; `score_set:` / `score_axes:` apply to the scoring batch only (cells whose
// training configs agree share one training), `table:` and `paper:` lay out the paper's table
// (experiments/study_table.hpp). Every path is resolved when read; LoadStudyConfig throws ConfigError naming
// the study file and the key on anything it cannot use.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

namespace sd {

// One key path of the experiment config (e.g. traffic.yellow_scale) and the values it takes.
struct StudyAxis {
  std::string key;                 // dotted key path of the experiment config
  std::vector<YAML::Node> values;  // as written in the study file
  std::string study_key;           // where the study file gives it: axes.<key> or zip[i].<key>
  bool score_only = false;         // a score_axes: axis: set in the scoring batch, not in the training
};

// Axes crossed with all others (one axis) or zipped (values go together, equal lengths).
struct StudyAxisGroup {
  std::vector<StudyAxis> axes;
  bool zip = false;
  std::size_t size() const { return axes.empty() ? 0 : axes.front().values.size(); }
};

struct StudyAgent {
  std::string name;          // as in cell names and study.md
  std::string spec;          // autopilot | ppo:<absolute checkpoint> ("" for a training row)
  YAML::Node observation;    // overrides merged into the config's observation: section (or null)
  std::string train_config;  // absolute path of a `sumodrive train` config ("" = none)
  // `from: AGENT`: a scoring-only agent that scores the checkpoint of the training row AGENT
  // (same cell point) with its own observation overrides, without training.
  std::string from;
  bool trains() const { return !train_config.empty(); }
};

// `table: {rows: agent, mean_over: [AXIS...], std_over: [AXIS...]}`: one row per agent; per
// value of the std_over axes (e.g. training seeds) the episode-weighted mean over its cells (every
// other axis, e.g. the towns), then the mean and std over those values.
struct StudyTable {
  bool given = false;
  std::vector<std::string> mean_over, std_over;  // axis key paths
};

struct StudyHeatmap {
  std::string x, y, metric;  // axis key paths and a metric of the cells' summaries
};

struct StudyPlot {
  std::string x, metric;  // a numeric axis key path and a metric
};

// A sub-grid of a study (`grids:`): its own fixed overrides, axes, agents and seeds, on top of
// the study's `set:`; its cells are named <grid>__<agent>__... (the top level's cells have no
// prefix). Lets a study run costly rows (e.g. the cameras) on fewer cells than the rest.
struct StudyGrid {
  std::string name;                                           // "" for the study's top level
  std::vector<std::pair<std::string, YAML::Node>> set;        // after the study's set
  std::vector<std::pair<std::string, YAML::Node>> score_set;  // after the study's score_set
  std::vector<StudyAxisGroup> groups;
  std::vector<std::size_t> agents;  // indices into StudyConfig::agents
  std::vector<int> seeds;           // empty: the study's
  std::string prefix;               // its keys in the study file: "grids[i]." ("" for the top level)
};

struct StudyConfig {
  std::string file;         // the study file
  std::string name;         // `name:` or the file stem
  std::string base_config;  // absolute path of the experiment config every cell derives from
  std::vector<std::pair<std::string, YAML::Node>> set;        // `set:` key path -> value, in every cell
  std::vector<std::pair<std::string, YAML::Node>> score_set;  // `score_set:`: scoring batches only
  std::vector<StudyAxisGroup> groups;
  std::vector<StudyAgent> agents;
  std::vector<int> seeds;  // empty: the base config's seeds
  bool has_heatmap = false;
  StudyHeatmap heatmap;
  std::vector<StudyPlot> plots;
  StudyTable table;
  YAML::Node paper;  // `paper:` {agent: {driving_score|route_completion|infraction_score: value}} or null
  // The sub-grids when the file has `grids:` (empty: one grid of `groups` and every agent).
  // With grids, `groups` is the union of their axes (values merged), for plots and study.json.
  std::vector<StudyGrid> grids;

  // The axis with key path `key`, or nullptr.
  const StudyAxis* FindAxis(const std::string& key) const;
};

// The study's grids: `grids`, or the one implicit grid of `groups` and every agent.
std::vector<StudyGrid> StudyGrids(const StudyConfig& study);

// Reads and checks `file` (keys, types, empty axes, zip lengths, checkpoints, plot axes). The
// values themselves are checked against the experiment config reader by PrepareStudyCells.
StudyConfig LoadStudyConfig(const std::string& file);

}  // namespace sd
