// `sumodrive batch-worker` (internal, hidden from --help): the child process in which `batch`
// runs its episodes (experiments/episode_process.hpp), so that SUMO aborting or segfaulting
// inside libsumo kills this process and not the batch. It builds its own BatchScene, then reads
// requests "ROUTE_INDEX SEED\n" on stdin and answers each with the episode's EpisodeToJson as
// one line on --result-fd; it exits 0 when stdin closes.
//
// With the libtraci backend, a SUMO server that dies by a signal mid-episode makes the worker
// answer that episode as crashed (reason "the SUMO server died (signal N, ...)", DS, RC, IS 0)
// and exit 0: its scene has no simulation left, and `batch` starts a fresh worker. A server
// ended by SIGINT, SIGTERM or SIGHUP (stopped with the batch) is no crash: the worker exits
// 130 or 143, which `batch` reads as interrupted.
//
// Test hooks: SUMODRIVE_TEST_CRASH_EPISODE=ROUTE:SEED:SIG (SIG one of SEGV, ABRT, BUS, KILL)
// makes the worker print a line to stderr and raise that signal 20 ticks into that episode,
// standing in for a SUMO crash; SUMODRIVE_TEST_KILL_SUMO_SERVER=ROUTE:SEED:SIG sends that
// signal to the worker's child processes (the libtraci SUMO server) instead.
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
