// The flags of `sumodrive collect` that are checked before any episode runs.
#include <gtest/gtest.h>

#include <string>

#include "cli_run.hpp"
#include "temp_folder.hpp"

namespace {

using sd_test::RunResult;
using sd_test::Sumodrive;

// A size in hours under one frame is refused naming --hours and the smallest size, not as
// "no size given"; so is a size no collection could reach.
TEST(CollectCommand, HoursUnderOneFrameOrBeyondAnyRunExitTwoNamingTheFlag) {
  sd_test::TempFolder d("collect_hours");
  const std::string out = " --out " + (d.path() / "ds").string();
  RunResult r = Sumodrive("collect --hours 0.00001" + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--hours': less than one frame"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2.78e-05 h"), std::string::npos) << r.output;  // one 0.1 s frame
  EXPECT_EQ(r.output.find("no dataset size"), std::string::npos) << r.output;
  r = Sumodrive("collect --hours 1e300" + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--hours': expected at most 1e5 h"), std::string::npos) << r.output;
  EXPECT_LT(r.output.size(), 400u) << r.output;
}

}  // namespace
