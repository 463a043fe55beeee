// RuntimeFailure: the exception type for failures of the machine or of a process the program
// depends on, not of its input: a failed fork, a SUMO server that exits or never listens, a
// disk that fills up. The command-line program turns it into a message on stderr and exit
// status 3 (bad input, ConfigError, exits 2).
#pragma once

#include <stdexcept>
#include <string>

namespace sd {

class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sd
