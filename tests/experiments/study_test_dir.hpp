// Helpers of the study tests: a fresh temp folder unique to this test run (mkdtemp), and the
// smoke study's path.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sd_test {

// /tmp/sumodrive_study_<name>_XXXXXX, created empty.
inline std::filesystem::path StudyTempDir(const std::string& name) {
  std::string tmpl = (std::filesystem::temp_directory_path() / ("sumodrive_study_" + name + "_XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) return {};
  return tmpl;
}

inline std::string SmokeStudy() {
  return std::string(SD_SOURCE_DIR) + "/experiments/studies/traffic_lights_smoke.yaml";
}

}  // namespace sd_test
