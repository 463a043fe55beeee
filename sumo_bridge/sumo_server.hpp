// SumoServer: the `sumo --remote-port P --num-clients 1` child process of the libtraci
// backend. It listens on 127.0.0.1 only (SUMO 1.15 binds every interface; the
// loopback_bind_shim module preloaded into it rebinds to loopback, and Start checks the
// listening address in /proc/net/tcp), its stderr goes to a log file, and when it dies
// Describe() says how, with the log's last lines.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace sd {

struct SumoServer {
  pid_t pid = -1;
  int port = 0;          // TCP port on 127.0.0.1
  std::string log_file;  // the server's stdout and stderr
  int end_signal = 0;    // the signal it died by, once DescribeSumoServer reaped it (0: none)
};

// Forks and execs `args` (SumoArgs) with the server options; returns once it listens on
// 127.0.0.1:port. RuntimeFailure (after killing it) when it exits first, does not listen
// within 30 s, or listens on any other address.
SumoServer StartSumoServer(const std::vector<std::string>& args);
// Waits up to `grace_ms` for it to exit, then kills it; removes the log.
void StopSumoServer(SumoServer& server, int grace_ms = 2000);
// "the SUMO server died (signal 9, Killed)" / "exited with status 1" / "is still running",
// then its last log lines. Reaps it when it has ended (waits up to 1 s for that).
std::string DescribeSumoServer(SumoServer& server);

// Local IPv4 addresses ("127.0.0.1", "0.0.0.0") of the sockets listening on `port`, from
// /proc/net/tcp (and any IPv6 listener as "::"-style hex); empty when none.
std::vector<std::string> ListeningAddresses(int port);

}  // namespace sd
