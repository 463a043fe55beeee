// The config's network checked before SUMO sees it (sumo_bridge/network_check.hpp): what
// SUMO 1.15 cannot load or run is a ConfigError naming the net, the element and the fix,
// unless `scenario.network_fixes: true`; then the config drives a patched copy (written once
// per network content into the temporary folder, the same path in every process of a run),
// and `batch` copies it into its run folder and lists the changes (stderr, summary.json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiments/experiment_config.hpp"

namespace sd {

class YamlReader;

// Reads `network_fixes` / `scenario.network_fixes`, checks c.network, repoints it (and
// c.env.net_file) at the patched copy when fixes were asked for and needed.
void CheckConfigNetwork(YamlReader& y, ExperimentConfig& c);

// The patched copy beside the run: OUT/<net name>.fixed.net.xml; says on stderr what changed.
// Does nothing when the network needed no fix.
void RecordNetworkFixes(const ExperimentConfig& c, const std::string& out_dir);

// {"original": ..., "patched": ..., "changes": [...]} for summary.json.
nlohmann::json NetworkFixesJson(const ExperimentConfig& c, const std::string& out_dir);

}  // namespace sd
