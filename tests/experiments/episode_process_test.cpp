// EpisodeProcess against stand-in workers (/bin/sh scripts speaking the worker's protocol:
// requests on stdin, one result line on fd 3), so each way a worker can end is exercised in
// milliseconds; the real worker is covered by the batch tests in cli_test.cpp.
#include "experiments/episode_process.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/stop_signal.hpp"

namespace sd {
namespace {

// A result line for request "$i $s": route r$i, seed $s.
const std::string kAnswer =
    "printf '{\"route\":\"r%s\",\"seed\":%s,\"driving_score\":0.5,\"route_completion\":1,\"infraction_score\":0.5,"
    "\"infractions\":{},\"end\":\"completed\",\"sim_seconds\":1,\"steps\":10,\"events\":[]}\\n' \"$i\" \"$s\" >&3";

std::vector<std::string> Worker(const std::string& script) { return {"/bin/sh", "-c", script}; }

TEST(EpisodeProcess, OneWorkerAnswersEveryEpisode) {
  EpisodeProcess p(Worker("while read i s; do " + kAnswer + "; done"));
  const EpisodeOutcome a = p.Run(0, 7);
  const pid_t pid = p.pid();
  const EpisodeOutcome b = p.Run(3, 8);
  ASSERT_EQ(a.kind, EpisodeOutcome::Kind::Finished);
  ASSERT_EQ(b.kind, EpisodeOutcome::Kind::Finished);
  EXPECT_EQ(a.result.route, "r0");
  EXPECT_EQ(a.result.seed, 7);
  EXPECT_EQ(b.result.route, "r3");
  EXPECT_EQ(b.result.score.driving_score, 0.5);
  EXPECT_EQ(p.pid(), pid);  // the same process ran both
}

// A worker killed by SIGABRT (SUMO's failed assertion) costs that episode: Crashed, with the
// signal and its last stderr lines; the next episode runs in a fresh worker.
TEST(EpisodeProcess, AWorkerThatDiesBySignalIsACrashAndTheNextEpisodeGetsANewOne) {
  EpisodeProcess p(
      Worker("while read i s; do if [ \"$i\" = 1 ]; then echo 'MSVehicle.cpp: Assertion failed' >&2; "
             "kill -ABRT $$; fi; " +
             kAnswer + "; done"));
  ASSERT_EQ(p.Run(0, 0).kind, EpisodeOutcome::Kind::Finished);
  const pid_t first = p.pid();
  const EpisodeOutcome crash = p.Run(1, 0);
  EXPECT_EQ(crash.kind, EpisodeOutcome::Kind::Crashed);
  EXPECT_EQ(crash.signal, SIGABRT);
  ASSERT_FALSE(crash.last_stderr.empty());
  EXPECT_EQ(crash.last_stderr.back(), "MSVehicle.cpp: Assertion failed");
  EXPECT_EQ(p.pid(), -1);
  const EpisodeOutcome next = p.Run(2, 0);
  ASSERT_EQ(next.kind, EpisodeOutcome::Kind::Finished);
  EXPECT_EQ(next.result.route, "r2");
  EXPECT_NE(p.pid(), first);
}

// Exiting with a status is no crash: the batch stops (2: bad input, else a runtime failure)
// with the worker's last messages.
TEST(EpisodeProcess, AWorkerThatExitsWithAStatusThrowsWithItsLastMessages) {
  EpisodeProcess failing(Worker("read i s; echo 'sumodrive: error: disk full' >&2; exit 3"));
  try {
    failing.Run(0, 0);
    FAIL() << "exit 3 was not reported";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("exited with status 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos) << e.what();
  }
  EpisodeProcess refusing(Worker("read i s; echo 'c.yaml: changed' >&2; exit 2"));
  EXPECT_THROW(refusing.Run(0, 0), ConfigError);
}

// What the worker writes to stderr while an episode runs (SUMO's warnings) comes back with
// that episode's result, and only with that one.
TEST(EpisodeProcess, EachEpisodeCarriesTheStderrLinesWrittenWhileItRan) {
  EpisodeProcess p(
      Worker("while read i s; do if [ \"$i\" = 0 ]; then echo \"Warning: Teleporting vehicle 'v$s'\" >&2; "
             "echo 'Warning: second' >&2; fi; " +
             kAnswer + "; done"));
  const EpisodeOutcome a = p.Run(0, 4);
  const EpisodeOutcome b = p.Run(1, 4);
  ASSERT_EQ(a.kind, EpisodeOutcome::Kind::Finished);
  EXPECT_EQ(a.result.messages, (std::vector<std::string>{"Warning: Teleporting vehicle 'v4'", "Warning: second"}));
  EXPECT_TRUE(b.result.messages.empty());
}

// The lines kept per episode are capped, with a line saying how many were left out.
TEST(EpisodeProcess, AnEpisodesStderrLinesAreCapped) {
  EpisodeProcess p(Worker("read i s; n=0; while [ $n -lt 250 ]; do echo \"Warning: $n\" >&2; n=$((n+1)); done; " +
                          kAnswer + "; read i s"));
  const EpisodeOutcome a = p.Run(0, 0);
  ASSERT_EQ(a.result.messages.size(), 201u);
  EXPECT_EQ(a.result.messages.front(), "Warning: 0");
  EXPECT_EQ(a.result.messages[199], "Warning: 199");
  EXPECT_EQ(a.result.messages.back(), "(50 more lines not kept)");
}

// A worker that reports its episode crashed (its libtraci SUMO server died) and ends: the
// result keeps the worker's reason and gets its last stderr lines; the next episode runs in
// a fresh worker.
TEST(EpisodeProcess, ACrashedResultRetiresTheWorker) {
  const std::string crashed =
      "printf '{\"route\":\"r%s\",\"seed\":%s,\"driving_score\":0,\"route_completion\":0,\"infraction_score\":0,"
      "\"infractions\":{},\"end\":\"crashed\",\"sim_seconds\":0,\"steps\":0,\"events\":[],\"crash\":"
      "{\"signal\":\"SIGKILL\",\"signal_number\":9,\"last_stderr\":[],\"reason\":\"the SUMO server died\"}}\\n' "
      "\"$i\" \"$s\" >&3";
  EpisodeProcess p(Worker("while read i s; do if [ \"$i\" = 1 ]; then echo 'sumo: Error: gone' >&2; " + crashed +
                          "; echo 'sumo: Warning: after' >&2; exit 0; fi; " + kAnswer + "; done"));
  ASSERT_EQ(p.Run(0, 0).kind, EpisodeOutcome::Kind::Finished);
  const pid_t first = p.pid();
  const EpisodeOutcome c = p.Run(1, 0);
  ASSERT_EQ(c.kind, EpisodeOutcome::Kind::Finished);
  EXPECT_EQ(c.result.crash_signal, 9);
  EXPECT_EQ(c.result.crash_reason, "the SUMO server died");
  EXPECT_EQ(c.result.crash_stderr, (std::vector<std::string>{"sumo: Error: gone", "sumo: Warning: after"}));
  EXPECT_EQ(p.pid(), -1);
  const EpisodeOutcome next = p.Run(2, 0);
  ASSERT_EQ(next.kind, EpisodeOutcome::Kind::Finished);
  EXPECT_EQ(next.result.route, "r2");
  EXPECT_NE(p.pid(), first);
}

// A stop signal received while an episode runs ends the worker and returns Interrupted.
TEST(EpisodeProcess, AStopSignalAbandonsTheRunningEpisode) {
  StopSignal stop;
  EpisodeProcess p(Worker("read i s; kill -TERM $PPID; exec sleep 30"));
  const EpisodeOutcome o = p.Run(0, 0);
  EXPECT_EQ(o.kind, EpisodeOutcome::Kind::Interrupted);
  EXPECT_EQ(o.signal, SIGTERM);
  EXPECT_EQ(p.pid(), -1);  // the worker is gone, not left sleeping
}

// A worker ended by SIGINT (Ctrl-C reaches the whole process group) is interrupted, not crashed.
TEST(EpisodeProcess, AWorkerEndedBySigintIsInterruptedNotCrashed) {
  EpisodeProcess p(Worker("read i s; kill -INT $$; exec sleep 30"));
  const EpisodeOutcome o = p.Run(0, 0);
  EXPECT_EQ(o.kind, EpisodeOutcome::Kind::Interrupted);
  EXPECT_EQ(o.signal, SIGINT);
}

// A batch killed outright (SIGKILL: no chance to clean up) takes its worker with it, instead of
// leaving it to run an orphaned episode.
TEST(EpisodeProcess, TheWorkerDiesWithTheBatch) {
  int pid_pipe[2];
  ASSERT_EQ(pipe(pid_pipe), 0);
  const pid_t batch = fork();
  ASSERT_GE(batch, 0);
  if (batch == 0) {  // stands in for the batch: starts a worker that reports its pid, then waits
    EpisodeProcess p(Worker("read i s; echo $$ >&" + std::to_string(pid_pipe[1]) + "; exec sleep 30"));
    fcntl(pid_pipe[1], F_SETFD, 0);
    p.Run(0, 0);
    _exit(0);
  }
  char buf[32] = {0};
  ASSERT_GT(read(pid_pipe[0], buf, sizeof(buf) - 1), 0);
  const pid_t worker = std::atoi(buf);
  ASSERT_GT(worker, 0);
  EXPECT_EQ(kill(worker, 0), 0);  // alive while the batch is
  kill(batch, SIGKILL);
  waitpid(batch, nullptr, 0);
  bool gone = false;
  for (int k = 0; k < 200 && !gone; ++k) {
    gone = kill(worker, 0) != 0;
    if (!gone) usleep(10000);
  }
  EXPECT_TRUE(gone) << "worker " << worker << " outlived the batch";
  close(pid_pipe[0]);
  close(pid_pipe[1]);
}

}  // namespace
}  // namespace sd
