#include "experiments/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"

namespace sd {
namespace {

// The pid recorded in the lock file, or "" when there is none.
std::string HolderPid(int fd) {
  char buf[32] = {0};
  const ssize_t n = pread(fd, buf, sizeof(buf) - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

RunLock::RunLock(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / ".lock").string();
  // O_CLOEXEC: the episode workers this run starts must not hold the folder after it ends.
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw RuntimeFailure("cannot open the run lock " + path + ": " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string pid = HolderPid(fd_);
    close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK) throw RuntimeFailure("cannot lock " + path + ": " + std::strerror(err));
    throw ConfigError(dir, "--out",
                      "the folder is in use by another sumodrive run (pid " + (pid.empty() ? "unknown" : pid) + ")",
                      "wait for it to end, or give another --out");
  }
  const std::string me = std::to_string(getpid()) + "\n";
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    const int err = errno;
    close(fd_);
    fd_ = -1;
    throw RuntimeFailure("cannot write the run lock " + path + ": " + std::strerror(err));
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) close(fd_);  // releases the flock
}

}  // namespace sd
