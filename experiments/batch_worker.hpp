// `sumodrive batch-worker` (internal, hidden from --help): the child process in which `batch`
// runs its episodes (experiments/episode_process.hpp), so that SUMO aborting or segfaulting
// inside libsumo kills this process and not the batch. It builds its own BatchScene, then reads
// requests "ROUTE_INDEX SEED\n" on stdin and answers each with the episode's EpisodeToJson as
// one line on --result-fd; it exits 0 when stdin closes.
//
// Test hook: SUMODRIVE_TEST_CRASH_EPISODE=ROUTE:SEED:SIG (SIG one of SEGV, ABRT, BUS, KILL)
// makes the worker print a line to stderr and raise that signal 20 ticks into that episode,
// standing in for a SUMO crash.
#pragma once

#include <string>

namespace sd {

struct BatchWorkerOptions {
  std::string config_file, agent;
  std::string fingerprint;  // the batch's RunFingerprint as JSON; the worker refuses another
  int result_fd = -1;
};

int RunBatchWorker(const BatchWorkerOptions& options);

}  // namespace sd
