// Helpers of the MPI tests: whether `mpirun` and an MPI build are here, and the command line
// of `mpirun -np N build/sumodrive ...` (as root Open MPI wants --allow-run-as-root; on this
// 2-core machine two ranks need --oversubscribe).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tests/experiments/cli_run.hpp"

namespace sd_test {

// "" when the MPI tests can run; else why not (the reason a test skips with).
inline std::string MpiMissing() {
#ifndef SUMODRIVE_HAVE_MPI
  return "sumodrive was built without MPI";
#else
  if (Shell("command -v mpirun").status != 0) return "mpirun is not installed (openmpi-bin)";
  return "";
#endif
}

inline std::string MpirunLine(int ranks, const std::string& args) {
  return "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " + SD_BINARY_DIR +
         "/sumodrive " + args;
}

inline RunResult Mpirun(int ranks, const std::string& args) { return Shell(MpirunLine(ranks, args)); }

inline nlohmann::json ReadJsonFile(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace sd_test
