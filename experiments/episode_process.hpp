// EpisodeProcess: the parent side of `batch`'s crash isolation. It runs episodes in a child
// process, `sumodrive batch-worker` (experiments/batch_worker.hpp), started by fork + exec of
// this same program (/proc/self/exe) and kept for the following episodes; when SUMO (or
// anything in the child) dies by a signal, only the running episode is lost: it comes back as
// Crashed with the signal and the child's last stderr lines, and the next episode starts a
// fresh child.
//
// Why re-exec and not a bare fork(): libsumo keeps a process-wide singleton and LibTorch starts
// thread pools, neither of which survives fork() reliably; a fresh program builds its own SUMO
// and agent from the config file, as any `batch` does, so the episodes stay a pure function of
// (config, route, seed) and the summary matches an in-process run. The child's stderr passes
// through to ours (SUMO's warnings stay visible); its last lines are kept for the record of a
// crash and each episode's lines (at most 200) go into its result.
#pragma once

#include <sys/types.h>

#include <deque>
#include <string>
#include <vector>

#include "experiments/episode_runner.hpp"

namespace sd {

struct EpisodeOutcome {
  enum class Kind { Finished, Crashed, Interrupted };
  Kind kind = Kind::Finished;
  // Finished: the episode as the child reported it, with the child's stderr lines written while
  // it ran as result.messages (SUMO's warnings). When the child's SUMO server died (libtraci),
  // the child reports the episode crashed (result.crash_signal, crash_reason) and ends: this
  // object's last stderr lines become result.crash_stderr and the next Run starts a fresh child.
  EpisodeResult result;
  int signal = 0;                        // Crashed: the child's fatal signal; Interrupted: the stop signal
  std::vector<std::string> last_stderr;  // Crashed: the child's last stderr lines (at most 20)
};

class EpisodeProcess {
 public:
  // `argv`: the worker's command line (program first); started on the first Run.
  explicit EpisodeProcess(std::vector<std::string> argv) : argv_(std::move(argv)) {}
  // Closes the child's stdin and waits for it to exit.
  ~EpisodeProcess();
  EpisodeProcess(const EpisodeProcess&) = delete;
  EpisodeProcess& operator=(const EpisodeProcess&) = delete;

  // Runs one episode in the child. A StopSignal received meanwhile ends the child (SIGTERM) and
  // returns Interrupted. A child that exits with a status instead of a result throws:
  // ConfigError for status 2, RuntimeFailure otherwise (its last stderr lines in the message).
  EpisodeOutcome Run(int route_index, int seed);

  pid_t pid() const { return pid_; }  // the running child, or -1

 private:
  void Start();
  bool Pump(std::string* result_line);  // false once the child's result pipe is closed
  EpisodeOutcome Received(const std::string& result_line);
  void ReadErrors(bool flush);
  EpisodeOutcome Reap(const std::string& what);
  void Abandon();
  int Finish();
  void CloseFds();

  std::vector<std::string> argv_;
  pid_t pid_ = -1;
  int to_child_ = -1, results_ = -1, errors_ = -1;
  std::string result_buf_, error_buf_;
  std::deque<std::string> tail_;
  std::vector<std::string> episode_lines_;  // stderr lines since the running episode's request
  std::size_t episode_dropped_ = 0;         // lines past the cap (kEpisodeLines)
};

}  // namespace sd
