// Helpers of the end-to-end tests: run the built sumodrive program, fresh temp folders.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/temp_dir.hpp"

namespace sd_test {
namespace fs = std::filesystem;

struct RunResult {
  int status = -1;
  std::string output;  // stdout + stderr
};

// Runs a shell command line; its stdout and stderr together.
inline RunResult Shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  RunResult r;
  std::FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline RunResult Sumodrive(const std::string& args) { return Shell(std::string(SD_BINARY_DIR) + "/sumodrive " + args); }

// A fresh, empty folder unique to this test run (tests/temp_dir.hpp).
inline fs::path TempDir(const std::string& name) { return TestTempDir("cli_" + name); }

inline fs::path Write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

}  // namespace sd_test
