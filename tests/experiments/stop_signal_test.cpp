#include "experiments/stop_signal.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <string>

namespace sd {
namespace {

TEST(StopSignal, RecordsSigintAndSigtermAndRestoresTheHandlersAfter) {
  {
    StopSignal stop;
    EXPECT_EQ(StopSignal::received(), 0);
    std::raise(SIGTERM);  // would end the test program without the handler
    EXPECT_EQ(StopSignal::received(), SIGTERM);
    std::raise(SIGINT);
    EXPECT_EQ(StopSignal::received(), SIGINT);
    EXPECT_EQ(StopSignal::ExitStatus(SIGINT), 130);
    EXPECT_EQ(StopSignal::ExitStatus(SIGTERM), 143);
  }
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
  StopSignal again;  // a new one starts with nothing received
  EXPECT_EQ(StopSignal::received(), 0);
}

TEST(StopSignal, SignalNamesAreTheSymbolicOnes) {
  EXPECT_EQ(std::string(SignalName(SIGSEGV)), "SIGSEGV");
  EXPECT_EQ(std::string(SignalName(SIGABRT)), "SIGABRT");
  EXPECT_EQ(std::string(SignalName(SIGKILL)), "SIGKILL");
  EXPECT_EQ(std::string(SignalName(1000)), "signal 1000");
}

}  // namespace
}  // namespace sd
