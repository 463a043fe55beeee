// A SUMO scenario file (.sumocfg) read for its background: the net, the route files (trips,
// flows, vTypes), the additional files (programmes, detectors, stops) and the begin time.
// Paths resolve against the .sumocfg's folder, as SUMO does.
#pragma once

#include <string>
#include <vector>

namespace sd {

struct SumoConfigFile {
  std::string file;                           // the .sumocfg, as given
  std::string net_file;                       // absolute; "" when it names none
  std::vector<std::string> route_files;       // absolute, in the file's order
  std::vector<std::string> additional_files;  // absolute, in the file's order
  bool has_begin = false;
  double begin = 0;  // s, <time><begin value="..."/>
};

// ConfigError naming `file` and the element on a missing file, bad XML, a begin that is no
// time, or a listed file that does not exist.
SumoConfigFile ReadSumoConfigFile(const std::string& file);

}  // namespace sd
