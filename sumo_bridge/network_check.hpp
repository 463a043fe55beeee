// Network check: what a .net.xml holds that SUMO 1.15 (the version sumodrive runs) cannot
// load or run, found before SUMO sees the file: vehicle classes newer than 1.15 (SUMO exits
// with "Unknown vehicle class"), multi-lane `bidi` edges (they trip SUMO 1.15's assertions).
// FixNetwork writes a patched copy: unknown classes dropped, `bidi` of multi-lane edges
// dropped (the edge pair then runs as two one-way edges).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sd {

struct NetworkProblem {
  std::string where;    // the element, e.g. "lane 'ab_0'" or "edge 'ab'"
  std::string problem;  // what SUMO 1.15 cannot do with it
  std::string fix;      // what network_fixes changes
};

struct NetworkCheck {
  std::string version;        // the <net version="..."> attribute ("" when absent)
  bool newer_format = false;  // version is newer than 1.15's own net format
  std::vector<NetworkProblem> problems;
};

// A vehicle class name that SUMO 1.15 parses (its own 27, "all", and the deprecated names
// it still accepts with a warning).
bool IsSumo115VehicleClass(std::string_view name);

// Reads `net_file`; ConfigError naming the file when it is missing or not XML.
NetworkCheck CheckNetwork(const std::string& net_file);

// Writes `net_file` with every problem fixed to `out_file` (a temporary file, then a rename:
// readers never see half a file) and returns one line per change made.
std::vector<std::string> FixNetwork(const std::string& net_file, const std::string& out_file);

}  // namespace sd
