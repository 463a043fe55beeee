// SUMO's command line: the tick length reaches SUMO as its step and action-step length.
#include "sumo_bridge/sumo_args.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sd {
namespace {

std::string ValueOf(const std::vector<std::string>& args, const std::string& flag) {
  auto it = std::find(args.begin(), args.end(), flag);
  return it == args.end() || it + 1 == args.end() ? "" : *(it + 1);
}

TEST(SumoArgs, TimesAreWholeMillisecondsAsSumoReadsThem) {
  EXPECT_EQ(SumoSeconds(0.1), "0.1");
  EXPECT_EQ(SumoSeconds(0.05), "0.05");
  EXPECT_EQ(SumoSeconds(1.0), "1");
  EXPECT_EQ(SumoSeconds(0.025), "0.025");
}

TEST(SumoArgs, StepAndActionStepFollowTheTick) {
  TrafficConfig c;
  c.dt = 0.05;
  const std::vector<std::string> args = SumoArgs("net.xml", c, 1, "");
  EXPECT_EQ(ValueOf(args, "--step-length"), "0.05");
  EXPECT_EQ(ValueOf(args, "--default.action-step-length"), "0.05");
  c.dt = 0.1;
  EXPECT_EQ(ValueOf(SumoArgs("net.xml", c, 1, ""), "--step-length"), "0.1");
}

}  // namespace
}  // namespace sd
