// `sumodrive import-osm FILE.osm --out networks/NAME`: an OpenStreetMap extract made into a
// town as networks/town01 is laid out (NAME.net.xml + routes.yaml): SUMO's netconvert with
// the options a driving study needs (sidewalks and crossings guessed, traffic lights guessed
// and joined, ramps, junction joining, geometry cleaned, UTM projection, no turnarounds), the
// net checked (sumo_bridge/network_check.hpp), train/test routes planned by SUMO's router and
// built (connected, drivable lanes), then a one-route smoke batch with the autopilot.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sd {

struct ImportOsmOptions {
  std::string osm_file;
  std::string out_dir;  // networks/NAME: the town's folder, NAME its name
  int train_routes = 12, test_routes = 6;
  double min_length = 200, max_length = 1500;  // m, of each route
  int seed = 0;                                // of the route draw
  bool no_smoke = false;                       // skip the smoke batch
  bool force = false;                          // overwrite a town already there
};

// netconvert's command line for `osm_file` -> `net_file` (without the program name).
std::vector<std::string> NetconvertOsmArgs(const std::string& osm_file, const std::string& net_file);

int RunImportOsm(const ImportOsmOptions& options);
void AddImportOsmCommand(CLI::App& app, int* exit_status);

}  // namespace sd
