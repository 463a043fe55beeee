#include "experiments/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef SD_SOURCE_DIR
#define SD_SOURCE_DIR "."
#endif

namespace sd {
namespace fs = std::filesystem;

namespace {

// <prefix>/share/sumodrive when this program runs as <prefix>/bin/sumodrive and it exists.
std::string InstalledShare() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path share = exe.parent_path().parent_path() / "share" / "sumodrive";
  return fs::is_directory(share / "networks", ec) ? share.string() : "";
}

}  // namespace

std::string DataDir() {
  if (const char* env = std::getenv("SUMODRIVE_DATA_DIR"); env && *env) return env;
  static const std::string installed = InstalledShare();  // fixed for the process's life
  return installed.empty() ? SD_SOURCE_DIR : installed;
}

std::string DataPath(const std::string& relative) { return (fs::path(DataDir()) / relative).string(); }

}  // namespace sd
