#include "sumo_bridge/ego_vehicle_type.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/runtime_failure.hpp"

namespace sd {

std::string WriteEgoVehicleType(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sumodrive_" + std::to_string(getpid()));
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path file = dir / ("ego_type_" + tag + ".add.xml");
  std::ofstream out(file);
  out << "<additional>\n  <vType id=\"" << kEgoBaseType << "\" timeToTeleport=\"-1\" timeToTeleportBidi=\"-1\"/>\n"
      << "</additional>\n";
  out.close();
  if (!out) throw RuntimeFailure(file.string() + ": cannot write the ego's vehicle type (check the temporary folder)");
  return file.string();
}

}  // namespace sd
