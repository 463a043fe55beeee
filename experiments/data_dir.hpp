// DataDir: where sumodrive finds the data it ships (networks/, experiments/configs/,
// experiments/models/): $SUMODRIVE_DATA_DIR when set; else the installed share folder next to
// the program (<prefix>/share/sumodrive for <prefix>/bin/sumodrive, as `cmake --install` lays it
// out); else the source tree the program was built from.
#pragma once

#include <string>

namespace sd {

std::string DataDir();
// DataDir()/<relative>, e.g. DataPath("experiments/models/route.pt").
std::string DataPath(const std::string& relative);

}  // namespace sd
