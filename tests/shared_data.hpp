// Where the tests find the data kept outside the repository (the real city networks): under
// the folder named by the environment variable SUMODRIVE_SHARED_DIR when it is set, else
// under ../shared next to the source tree. A test whose data is in neither skips.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace sd_test {

// The path of `relative` (e.g. "real-networks/x/x.net.xml") in the first of those folders that
// holds it; "" when none does.
inline std::string SharedFile(const std::string& relative) {
  std::vector<std::filesystem::path> roots;
  if (const char* dir = std::getenv("SUMODRIVE_SHARED_DIR")) roots.emplace_back(dir);
  roots.emplace_back(std::filesystem::path(SD_SOURCE_DIR) / ".." / "shared");
  for (const auto& root : roots)
    if (std::filesystem::exists(root / relative)) return (root / relative).string();
  return "";
}

}  // namespace sd_test
