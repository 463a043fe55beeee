// RunLock: one run at a time per output folder. Holds flock(2) on OUT/.lock for its lifetime
// (the kernel drops it when the process dies, so a killed run never leaves a stale lock) and
// writes the holder's pid into the file, so a second run into the same folder is refused
// naming that pid instead of mixing its episodes with the first run's.
#pragma once

#include <string>

namespace sd {

class RunLock {
 public:
  // Locks `dir`/.lock (the folder must exist). ConfigError naming the folder and the pid of
  // the run that holds it when another process (or another RunLock) has it.
  explicit RunLock(const std::string& dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace sd
