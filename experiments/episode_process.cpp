#include "experiments/episode_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/stop_signal.hpp"

namespace sd {
namespace {

constexpr std::size_t kTailLines = 20;
constexpr std::size_t kEpisodeLines = 200;  // stderr lines kept per episode
constexpr int kPollMs = 200;                // how soon a stop signal is noticed when the child is silent

using Clock = std::chrono::steady_clock;

void WriteAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Points `target` at `fd` across exec (dup2 leaves the close-on-exec flag set when they are equal).
void Redirect(int fd, int target) {
  if (fd == target)
    fcntl(target, F_SETFD, 0);
  else
    dup2(fd, target);
}

// Waits up to `grace` for the child, then kills it; its wait status.
int WaitForExit(pid_t pid, std::chrono::milliseconds grace) {
  const auto deadline = Clock::now() + grace;
  int status = 0;
  while (Clock::now() < deadline) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string Joined(const std::deque<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += "\n  " + l;
  return s.empty() ? " (none)" : s;
}

}  // namespace

EpisodeProcess::~EpisodeProcess() {
  if (pid_ < 0) return;
  close(to_child_);  // the worker ends at the end of its input
  to_child_ = -1;
  WaitForExit(pid_, std::chrono::seconds(10));
  CloseFds();
}

void EpisodeProcess::Start() {
  int in[2], res[2], err[2];
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(res, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0)
    throw RuntimeFailure(std::string("cannot create the episode worker's pipes: ") + std::strerror(errno));
  std::vector<char*> argv;
  for (std::string& a : argv_) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw RuntimeFailure(std::string("cannot fork the episode worker: ") + std::strerror(errno));
  if (pid == 0) {                      // the child: only async-signal-safe calls until exec
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // a batch killed outright takes its worker with it
    if (getppid() != parent) _exit(1);
    Redirect(in[0], 0);
    Redirect(err[1], 2);
    Redirect(res[1], 3);  // last: in[0] or err[1] may have been fd 3
    signal(SIGPIPE, SIG_DFL);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(in[0]);
  close(res[1]);
  close(err[1]);
  pid_ = pid;
  to_child_ = in[1];
  results_ = res[0];
  errors_ = err[0];
  fcntl(results_, F_SETFL, O_NONBLOCK);
  fcntl(errors_, F_SETFL, O_NONBLOCK);
  result_buf_.clear();
  error_buf_.clear();
  tail_.clear();
}

void EpisodeProcess::CloseFds() {
  for (int* fd : {&to_child_, &results_, &errors_})
    if (*fd >= 0) {
      close(*fd);
      *fd = -1;
    }
  pid_ = -1;
}

EpisodeOutcome EpisodeProcess::Run(int route_index, int seed) {
  if (pid_ < 0) Start();
  episode_lines_.clear();
  episode_dropped_ = 0;
  // A child that died already makes this write fail (EPIPE, SIGPIPE is ignored): Pump sees EOF.
  WriteAll(to_child_, std::to_string(route_index) + " " + std::to_string(seed) + "\n");
  std::string line;
  while (Pump(&line)) {
    if (StopSignal::received()) {
      Abandon();
      EpisodeOutcome out;
      out.kind = EpisodeOutcome::Kind::Interrupted;
      out.signal = StopSignal::received();
      return out;
    }
    if (line.empty()) continue;
    return Received(line);
  }
  return Reap("episode " + std::to_string(route_index) + " seed " + std::to_string(seed));
}

// The child's result line as the outcome, with the episode's stderr lines. A crashed result
// (its SUMO server died) ends the child, which has nothing left to run episodes with.
EpisodeOutcome EpisodeProcess::Received(const std::string& line) {
  EpisodeOutcome out;
  try {
    out.result = EpisodeFromJson(nlohmann::json::parse(line));
  } catch (const std::exception& e) {
    throw RuntimeFailure(std::string("the episode worker sent an unreadable result: ") + e.what());
  }
  if (out.result.crash_signal != 0) {
    close(to_child_);
    to_child_ = -1;
    Finish();
    out.result.crash_stderr.assign(tail_.begin(), tail_.end());
  } else if (errors_ >= 0) {
    ReadErrors(false);  // what the child wrote before its result (the pipe is non-blocking)
  }
  out.result.messages = episode_lines_;
  if (episode_dropped_ > 0)
    out.result.messages.push_back("(" + std::to_string(episode_dropped_) + " more lines not kept)");
  return out;
}

// One poll of the child's pipes; sets *result_line when a whole result line has arrived.
bool EpisodeProcess::Pump(std::string* result_line) {
  result_line->clear();
  pollfd fds[2] = {{results_, POLLIN, 0}, {errors_, POLLIN, 0}};
  const int n = poll(fds, errors_ >= 0 ? 2 : 1, kPollMs);
  if (n < 0) return true;  // EINTR: the caller looks at the stop signal
  if (errors_ >= 0 && fds[1].revents) ReadErrors(false);
  if (!fds[0].revents) return true;
  char buf[65536];
  const ssize_t got = read(results_, buf, sizeof(buf));
  if (got == 0) return false;
  if (got < 0) return errno == EINTR || errno == EAGAIN;
  result_buf_.append(buf, static_cast<std::size_t>(got));
  const std::size_t nl = result_buf_.find('\n');
  if (nl != std::string::npos) {
    *result_line = result_buf_.substr(0, nl);
    result_buf_.erase(0, nl + 1);
  }
  return true;
}

// Forwards the child's complete stderr lines to ours and keeps the last ones.
void EpisodeProcess::ReadErrors(bool flush) {
  char buf[8192];
  ssize_t got;
  while ((got = read(errors_, buf, sizeof(buf))) > 0) error_buf_.append(buf, static_cast<std::size_t>(got));
  if (got == 0) {  // the child (and whatever it started) closed its stderr
    close(errors_);
    errors_ = -1;
    flush = true;
  }
  std::size_t nl;
  while ((nl = error_buf_.find('\n')) != std::string::npos || (flush && !error_buf_.empty())) {
    const std::string line = error_buf_.substr(0, nl == std::string::npos ? error_buf_.size() : nl);
    error_buf_.erase(0, nl == std::string::npos ? error_buf_.size() : nl + 1);
    WriteAll(2, line + "\n");
    tail_.push_back(line);
    if (tail_.size() > kTailLines) tail_.pop_front();
    if (episode_lines_.size() < kEpisodeLines)
      episode_lines_.push_back(line);
    else
      ++episode_dropped_;
  }
}

// The child closed its result pipe: collect its last words and how it ended.
EpisodeOutcome EpisodeProcess::Reap(const std::string& what) {
  const pid_t pid = pid_;
  const int status = Finish();
  EpisodeOutcome out;
  out.last_stderr.assign(tail_.begin(), tail_.end());
  if (WIFSIGNALED(status)) {
    out.signal = WTERMSIG(status);
    const bool stopped = out.signal == SIGINT || out.signal == SIGTERM || out.signal == SIGHUP;
    out.kind = stopped ? EpisodeOutcome::Kind::Interrupted : EpisodeOutcome::Kind::Crashed;
    return out;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 130 || code == 143) {
    out.kind = EpisodeOutcome::Kind::Interrupted;
    out.signal = code - 128;
    return out;
  }
  const std::string msg = "the episode worker (pid " + std::to_string(pid) + ") running " + what +
                          " exited with status " + std::to_string(code) + "; its last messages:" + Joined(tail_);
  if (code == 2) throw ConfigError("", "batch-worker", msg);
  throw RuntimeFailure(msg);
}

// Reads the child's stderr until it closes, waits for the child and closes our ends; its wait status.
int EpisodeProcess::Finish() {
  const auto deadline = Clock::now() + std::chrono::seconds(2);  // a SUMO server it started may hold stderr
  while (errors_ >= 0 && Clock::now() < deadline) {
    pollfd p{errors_, POLLIN, 0};
    if (poll(&p, 1, 100) > 0) ReadErrors(false);
  }
  if (errors_ >= 0) ReadErrors(true);
  const int status = WaitForExit(pid_, std::chrono::seconds(5));
  CloseFds();
  return status;
}

void EpisodeProcess::Abandon() {
  kill(pid_, SIGTERM);
  Reap("an interrupted episode");
}

}  // namespace sd
