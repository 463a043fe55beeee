// Test temp folders: one folder per test process, made with mkdtemp under $TMPDIR (or /tmp)
// on first use and removed when the process exits (kept with SUMODRIVE_KEEP_TEST_TMP=1), so
// two runs of the suite, or two suites at once, never share or clobber a folder, and no
// test writes into the source tree. Tests name their own folders inside it.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace sd_test {

class TestTempRoot {
 public:
  TestTempRoot() {
    std::string pattern = (std::filesystem::temp_directory_path() / "sumodrive-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TestTempRoot() {
    if (const char* keep = std::getenv("SUMODRIVE_KEEP_TEST_TMP"); keep && std::string(keep) == "1") return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TestTempRoot(const TestTempRoot&) = delete;
  TestTempRoot& operator=(const TestTempRoot&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// This process's temp root (made on first call).
inline const std::filesystem::path& TestTempRootPath() {
  static const TestTempRoot root;
  return root.path();
}

// `name` inside this process's temp root, not yet created (removed if it exists).
inline std::filesystem::path TestTempPath(const std::string& name) {
  const std::filesystem::path p = TestTempRootPath() / name;
  std::filesystem::remove_all(p);
  return p;
}

// A fresh, empty folder `name` inside this process's temp root.
inline std::filesystem::path TestTempDir(const std::string& name) {
  const std::filesystem::path p = TestTempPath(name);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace sd_test
