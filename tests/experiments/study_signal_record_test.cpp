// StudySignalRecord: its thread writes the prepared study.json (and prints its note once) at
// a SIGTERM although the caller never waits for signals (rank 0 busy writing its files while
// Open MPI's SIGKILL is 1 s away), hands the signal to the caller once, and leaves a signal no
// one took pending.
// Each case runs in a forked child: a process-directed signal must find every thread of the
// process with it blocked, which only a one-thread child guarantees.
#include "experiments/study_signal_record.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "temp_folder.hpp"

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string ReadText(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `body` in a child with SIGINT and SIGTERM blocked; its exit status (0 = all held).
int InChild(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigprocmask(SIG_BLOCK, &set, nullptr);
    _exit(body());
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

// Polls for up to `seconds` until `file` holds `text`.
bool Holds(const fs::path& file, const std::string& text, double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (ReadText(file) == text) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(StudySignalRecord, WritesThePreparedTextAtASignalWhileTheCallerIsBusy) {
  const sd_test::TempFolder dir("signal_record");
  const fs::path file = dir.path() / "study.json";
  const int status = InChild([&] {
    std::ofstream(file) << "running\n";
    if (!std::freopen((dir.path() / "stderr.txt").c_str(), "w", stderr)) return 9;
    sd::StudySignalRecord record(file.string());
    record.Prepare("first\n", "first note\n");
    record.Prepare("interrupted\n", "noted\n");  // the last prepared text counts
    if (record.caught() || record.take() != 0) return 1;
    kill(getpid(), SIGTERM);
    // The caller never waits for the signal: the thread alone writes the file.
    if (!Holds(file, "interrupted\n", 1.0)) return 2;
    if (!record.caught() || record.take() != SIGTERM || record.take() != 0) return 3;
    if (fs::exists(file.string() + ".signal.tmp." + std::to_string(getpid()))) return 4;
    record.WriteNow();  // again (the caller's own write after the signal): the note once
    return ReadText(dir.path() / "stderr.txt") == "noted\n" ? 0 : 5;
  });
  EXPECT_EQ(status, 0);
}

TEST(StudySignalRecord, NothingPreparedLeavesTheFileAndASignalNoOneTookStaysPending) {
  const sd_test::TempFolder dir("signal_record_pending");
  const fs::path file = dir.path() / "study.json";
  const int status = InChild([&] {
    std::ofstream(file) << "kept\n";
    {
      sd::StudySignalRecord record(file.string());
      kill(getpid(), SIGINT);
      const auto end = Clock::now() + std::chrono::seconds(1);
      while (!record.caught() && Clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (!record.caught()) return 1;
    }  // not taken: raised again
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGINT) != 1) return 2;
    return ReadText(file) == "kept\n" ? 0 : 3;
  });
  EXPECT_EQ(status, 0);
}

}  // namespace
