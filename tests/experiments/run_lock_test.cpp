#include "experiments/run_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <memory>
#include <string>

#include "core/config_error.hpp"
#include "temp_folder.hpp"

namespace sd {
namespace {

TEST(RunLock, ASecondLockOnTheFolderIsRefusedNamingTheHoldersPid) {
  sd_test::TempFolder d("run_lock");
  auto first = std::make_unique<RunLock>(d.path().string());
  try {
    RunLock second(d.path().string());
    FAIL() << "two locks on one folder";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(e.problem().find("pid " + std::to_string(getpid())), std::string::npos) << e.what();
  }
  first.reset();  // released: the folder can be locked again
  EXPECT_NO_THROW(RunLock again(d.path().string()));
}

// Another process is refused too, and a holder that dies releases the lock.
TEST(RunLock, AnotherProcessIsRefusedUntilTheHolderDies) {
  sd_test::TempFolder d("run_lock_proc");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t holder = fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {
    RunLock lock(d.path().string());
    (void)!write(ready[1], "x", 1);
    pause();  // until killed
    _exit(0);
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  try {
    RunLock mine(d.path().string());
    ADD_FAILURE() << "the folder of a running process was locked";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.problem().find("pid " + std::to_string(holder)), std::string::npos) << e.what();
  }
  kill(holder, SIGKILL);
  waitpid(holder, nullptr, 0);
  EXPECT_NO_THROW(RunLock mine(d.path().string()));
  close(ready[0]);
  close(ready[1]);
}

}  // namespace
}  // namespace sd
