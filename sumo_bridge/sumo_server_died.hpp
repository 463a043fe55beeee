// SumoServerDied: the RuntimeFailure of the libtraci backend when its SUMO server process died
// by a signal mid-run (an abort, a segfault, a kill). It carries the signal, so that a caller
// running episodes (the batch worker) can record the episode as crashed instead of failing the
// whole run; what() says how the server died, with its last output lines.
#pragma once

#include <string>

#include "core/runtime_failure.hpp"

namespace sd {

class SumoServerDied : public RuntimeFailure {
 public:
  SumoServerDied(const std::string& what, int signal) : RuntimeFailure(what), signal_(signal) {}
  int signal() const { return signal_; }  // the signal that ended the server (e.g. 11, SIGSEGV)

 private:
  int signal_;
};

}  // namespace sd
