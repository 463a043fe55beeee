// Child processes of `sumodrive study`: each step of a cell (`batch`, or `train` then `batch`)
// runs as /proc/self/exe in its own process group, with stdout and stderr appended to a log
// file, and is killed (SIGKILL) when the study process dies, so a `kill -9` of the study leaves
// no cell running. SIGINT, SIGTERM and SIGCHLD are blocked in the study and waited for with
// StudySignals::Wait, so no signal is lost between two checks.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace sd {

// Blocks SIGINT, SIGTERM and SIGCHLD while it lives (restoring the old mask after).
class StudySignals {
 public:
  StudySignals();
  ~StudySignals();
  StudySignals(const StudySignals&) = delete;
  StudySignals& operator=(const StudySignals&) = delete;

  // Waits up to `timeout_s` for one of them; returns SIGINT or SIGTERM when one came, else 0.
  int Wait(double timeout_s) const;
  const sigset_t& old_mask() const { return old_; }

 private:
  sigset_t set_, old_;
};

// Starts `argv` (argv[0] is the program to exec) as a child with the signal mask `mask` and
// this environment less the MPI launcher's variables (EnvironmentWithoutLauncher);
// RuntimeFailure when fork fails.
pid_t SpawnLogged(const std::vector<std::string>& argv, const std::string& log_file, const sigset_t& mask);

// A wait status as an exit code: the exit status, or 128 + n when killed by signal n.
int ExitCode(int wait_status);

}  // namespace sd
