#include "sumo_bridge/sumo_server.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "core/runtime_failure.hpp"

namespace sd {
namespace {
namespace fs = std::filesystem;

// A port that was free on 127.0.0.1 a moment ago (SUMO cannot be asked to pick one; when
// another process takes it first the server exits and StartSumoServer tries another).
int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(addr);
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    if (fd >= 0) close(fd);
    throw RuntimeFailure("libtraci backend: cannot find a free TCP port on 127.0.0.1");
  }
  const int port = ntohs(addr.sin_port);
  close(fd);
  return port;
}

// The preloaded module that makes SUMO bind 127.0.0.1 ($SUMODRIVE_LOOPBACK_SHIM, the build's,
// or the installed one next to the program).
std::string ShimPath() {
  if (const char* env = std::getenv("SUMODRIVE_LOOPBACK_SHIM")) return env;
  if (fs::exists(SD_LOOPBACK_SHIM)) return SD_LOOPBACK_SHIM;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed =
      exe.parent_path().parent_path() / "lib" / "sumodrive" / fs::path(SD_LOOPBACK_SHIM).filename();
  return ec || !fs::exists(installed) ? "" : installed.string();
}

std::string LogFile(int port) {
  const fs::path dir = fs::temp_directory_path() / ("sumodrive_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return (dir / ("sumo_server_" + std::to_string(port) + ".log")).string();
}

pid_t Spawn(std::vector<std::string> cmd, const std::string& log, const std::string& shim) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (out >= 0) {
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    close(out);
  }
  std::vector<char*> argv;
  for (auto& a : cmd) argv.push_back(a.data());
  argv.push_back(nullptr);
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  if (!shim.empty()) setenv("LD_PRELOAD", shim.c_str(), 1);
  execvp("sumo", argv.data());
  std::fprintf(stderr, "cannot run 'sumo': %s\n", std::strerror(errno));
  _exit(127);
}

std::string LastLines(const std::string& file, std::size_t n) {
  std::ifstream in(file);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    lines.push_back(line);
    if (lines.size() > n) lines.pop_front();
  }
  std::string out;
  for (const std::string& l : lines) out += "\n  sumo: " + l;
  return out.empty() ? "\n  (the server wrote nothing)" : out;
}

void Kill(SumoServer& s) {
  if (s.pid <= 0) return;
  kill(s.pid, SIGKILL);
  waitpid(s.pid, nullptr, 0);
  s.pid = -1;
}

// Polls until the server listens (true), exits (false, reaped) or 30 s pass (RuntimeFailure).
bool AwaitListening(SumoServer& s, int* status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (ListeningAddresses(s.port).empty()) {
    if (waitpid(s.pid, status, WNOHANG) == s.pid) {
      s.pid = -1;
      return false;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      Kill(s);
      throw RuntimeFailure("libtraci backend: the sumo server did not listen within 30 s" + LastLines(s.log_file, 5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Socket inodes of the listeners on `port` (/proc/net/tcp and tcp6).
std::vector<unsigned long> ListenerInodes(int port) {
  std::vector<unsigned long> out;
  for (const char* path : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      unsigned local_port = 0, state = 0;
      unsigned long inode = 0;
      if (std::sscanf(line.c_str(), "%*d: %*[0-9A-Fa-f]:%x %*s %x %*s %*s %*s %*d %*d %lu", &local_port, &state,
                      &inode) == 3 &&
          static_cast<int>(local_port) == port && state == 0x0A)
        out.push_back(inode);
    }
  }
  return out;
}

// True when every listener on `port` is a socket of process `pid` (not another process that
// took the port between FreePort and SUMO's bind).
bool ListenersBelongTo(int port, pid_t pid) {
  const std::vector<unsigned long> inodes = ListenerInodes(port);
  if (inodes.empty()) return false;
  std::error_code ec;
  for (unsigned long inode : inodes) {
    const std::string want = "socket:[" + std::to_string(inode) + "]";
    bool found = false;
    for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
      std::error_code ec2;
      found = found || fs::read_symlink(fd.path(), ec2).string() == want;
    }
    if (!found) return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> ListeningAddresses(int port) {
  std::vector<std::string> out;
  bool readable = false;
  for (const char* path : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(path);
    readable = readable || in.good();
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      unsigned local_port = 0, state = 0;
      char addr[80];
      if (std::sscanf(line.c_str(), "%*d: %79[0-9A-Fa-f]:%x %*s %x", addr, &local_port, &state) != 3 ||
          static_cast<int>(local_port) != port || state != 0x0A)
        continue;
      if (std::strlen(addr) == 8) {  // IPv4, little-endian hex
        const unsigned long a = std::strtoul(addr, nullptr, 16);
        out.push_back(std::to_string(a & 0xFF) + "." + std::to_string((a >> 8) & 0xFF) + "." +
                      std::to_string((a >> 16) & 0xFF) + "." + std::to_string((a >> 24) & 0xFF));
      } else {
        out.push_back(std::string("ipv6:") + addr);
      }
    }
  }
  if (!readable)
    throw RuntimeFailure(
        "libtraci backend: cannot read /proc/net/tcp to check that the sumo server listens on "
        "127.0.0.1 only");
  return out;
}

SumoServer StartSumoServer(const std::vector<std::string>& args) {
  const std::string shim = ShimPath();
  for (int attempt = 0;; ++attempt) {
    SumoServer s;
    s.port = FreePort();
    s.log_file = LogFile(s.port);
    std::vector<std::string> cmd = args;
    for (const std::string& a :
         {std::string("--remote-port"), std::to_string(s.port), std::string("--num-clients"), std::string("1")})
      cmd.push_back(a);
    s.pid = Spawn(cmd, s.log_file, shim);
    if (s.pid < 0) throw RuntimeFailure("libtraci backend: cannot fork the sumo server");
    int status = 0;
    if (!AwaitListening(s, &status)) {
      const std::string log = LastLines(s.log_file, 5);
      std::remove(s.log_file.c_str());
      if (attempt < 2 && log.find("Unable to create listening socket") != std::string::npos) continue;  // port taken
      throw RuntimeFailure("libtraci backend: the sumo server exited before listening (is 'sumo' on PATH?)" + log);
    }
    if (!ListenersBelongTo(s.port, s.pid)) {
      Kill(s);
      std::remove(s.log_file.c_str());
      if (attempt < 2) continue;  // another process took the port first
      throw RuntimeFailure("libtraci backend: another process listens on the sumo server's port " +
                           std::to_string(s.port) + " (three times)");
    }
    const std::vector<std::string> where = ListeningAddresses(s.port);
    for (const std::string& a : where) {
      if (a == "127.0.0.1") continue;
      Kill(s);
      throw RuntimeFailure("libtraci backend: the sumo server listens on " + a + ":" + std::to_string(s.port) +
                           ", not on 127.0.0.1 only (the loopback bind module '" + shim +
                           "' was not loaded; build target sd_loopback_bind or set SUMODRIVE_LOOPBACK_SHIM)");
    }
    return s;
  }
}

std::string DescribeSumoServer(SumoServer& s) {
  std::string how = "is still running";
  for (int i = 0; s.pid > 0 && i < 100; ++i) {
    int status = 0;
    if (waitpid(s.pid, &status, WNOHANG) == s.pid) {
      s.pid = -1;
      if (WIFSIGNALED(status)) {
        s.end_signal = WTERMSIG(status);
        how = "died (signal " + std::to_string(s.end_signal) + ", " + strsignal(s.end_signal) + ")";
      } else {
        how = "exited with status " + std::to_string(WEXITSTATUS(status));
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (s.pid <= 0 && how == "is still running") how = "has ended";
  return "the SUMO server " + how + "; its last output:" + LastLines(s.log_file, 5);
}

void StopSumoServer(SumoServer& s, int grace_ms) {
  for (int waited = 0; s.pid > 0 && waited < grace_ms; waited += 10) {
    if (waitpid(s.pid, nullptr, WNOHANG) == s.pid) s.pid = -1;
    if (s.pid > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  Kill(s);
  if (s.log_file.empty()) return;
  std::ifstream in(s.log_file);  // SUMO's warnings and errors, passed through as libsumo's are
  for (std::string line; std::getline(in, line);)
    if (line.find("Warning:") != std::string::npos || line.find("Error:") != std::string::npos)
      std::cerr << line << "\n";
  std::remove(s.log_file.c_str());
  s.log_file.clear();
}

}  // namespace sd
