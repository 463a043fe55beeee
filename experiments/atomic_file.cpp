#include "experiments/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"

namespace sd {

void WriteFileAtomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw ConfigError(path, "", "cannot write the file", "check that the folder is writable");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                  fsync(fileno(f)) == 0;
  std::fclose(f);
  if (!ok) {
    std::remove(tmp.c_str());
    throw RuntimeFailure(path + ": writing the file failed (disk full?)");
  }
  fs::rename(tmp, target);
}

}  // namespace sd
