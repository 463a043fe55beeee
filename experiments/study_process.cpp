#include "experiments/study_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "core/runtime_failure.hpp"
#include "experiments/mpi_world.hpp"

namespace sd {

StudySignals::StudySignals() {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  sigaddset(&set_, SIGCHLD);
  sigprocmask(SIG_BLOCK, &set_, &old_);
}

StudySignals::~StudySignals() {
  // Drop a pending SIGCHLD (the children are reaped) but keep SIGINT/SIGTERM for the caller.
  timespec zero{0, 0};
  sigset_t chld;
  sigemptyset(&chld);
  sigaddset(&chld, SIGCHLD);
  while (sigtimedwait(&chld, nullptr, &zero) > 0) {
  }
  sigprocmask(SIG_SETMASK, &old_, nullptr);
}

int StudySignals::Wait(double timeout_s) const {
  timespec t{static_cast<time_t>(timeout_s), static_cast<long>((timeout_s - static_cast<time_t>(timeout_s)) * 1e9)};
  const int sig = sigtimedwait(&set_, nullptr, &t);
  return sig == SIGINT || sig == SIGTERM ? sig : 0;
}

pid_t SpawnLogged(const std::vector<std::string>& argv, const std::string& log_file, const sigset_t& mask) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // A rank's cells run as plain processes, not as more ranks of the MPI job.
  const std::vector<std::string> env = EnvironmentWithoutLauncher();
  std::vector<char*> envp;
  for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw RuntimeFailure(std::string("study: fork failed: ") + std::strerror(errno));
  if (pid > 0) {
    setpgid(pid, pid);  // as the child does: a signal forwarded to the group right away reaches it
    return pid;
  }
  // The child: only async-signal-safe calls until exec.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(137);  // the study died before prctl
  setpgid(0, 0);
  const int fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  sigprocmask(SIG_SETMASK, &mask, nullptr);
  execve(args[0], args.data(), envp.data());
  _exit(127);
}

int ExitCode(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return -1;
}

}  // namespace sd
