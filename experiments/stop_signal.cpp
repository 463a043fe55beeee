#include "experiments/stop_signal.hpp"

#include <cstdio>
#include <cstring>

namespace sd {
namespace {

// The one process-wide state a signal handler can reach.
volatile std::sig_atomic_t g_received = 0;

extern "C" void RecordStopSignal(int signal) { g_received = signal; }

}  // namespace

StopSignal::StopSignal() {
  g_received = 0;
  struct sigaction sa {};
  sa.sa_handler = RecordStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignal::~StopSignal() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

int StopSignal::received() { return g_received; }

const char* SignalName(int signal) {
  static thread_local char buf[32];
  const char* abbrev = sigabbrev_np(signal);
  if (!abbrev) {
    std::snprintf(buf, sizeof(buf), "signal %d", signal);
    return buf;
  }
  std::snprintf(buf, sizeof(buf), "SIG%s", abbrev);
  return buf;
}

}  // namespace sd
