// A fresh temp folder unique to one test run (mkdtemp), removed when it goes out of scope.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <string>

namespace sd_test {

class TempFolder {
 public:
  explicit TempFolder(const std::string& name) {
    std::string tmpl = (std::filesystem::temp_directory_path() / ("sumodrive_" + name + "_XXXXXX")).string();
    if (mkdtemp(tmpl.data())) path_ = tmpl;
  }
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace sd_test
