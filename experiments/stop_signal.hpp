// StopSignal: SIGINT and SIGTERM turned into a request to stop, for the commands that must end
// cleanly (write what is finished, exit 130 or 143) instead of dying mid-write. While one is
// alive the two signals set a flag (no SA_RESTART, so a blocking poll() or read() returns
// EINTR); the destructor restores the handlers that were there before.
#pragma once

#include <csignal>

namespace sd {

class StopSignal {
 public:
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  // The signal received since construction (SIGINT or SIGTERM), or 0.
  static int received();
  // 128 + the signal: the shell's status for a process ended by it (130 SIGINT, 143 SIGTERM).
  static int ExitStatus(int signal) { return 128 + signal; }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// "SIGSEGV", "SIGABRT", ... ("signal N" for a number without a name).
const char* SignalName(int signal);

}  // namespace sd
