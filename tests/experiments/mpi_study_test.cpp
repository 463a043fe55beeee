// `study` under `mpirun -np 2` (experiments/study_command.cpp): not sharded over ranks, so it
// is refused with exit 2 and a message naming mpirun, before any cell runs or OUT is made.
#include <gtest/gtest.h>

#include <string>

#include "tests/experiments/mpi_run.hpp"

namespace {
using namespace sd_test;

TEST(MpiStudy, MoreThanOneRankIsRefusedBeforeAnyCellRuns) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_study");
  const std::string study = std::string(SD_SOURCE_DIR) + "/experiments/studies/traffic_lights.yaml";
  const RunResult r = Mpirun(2, "study --config " + study + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("mpirun -np"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--only"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
