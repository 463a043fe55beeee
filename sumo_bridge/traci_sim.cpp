// The libtraci backend: starts `sumo --remote-port P` on 127.0.0.1 with a free port as a
// child process, connects once the port listens (no libtraci start() with its 1 s retry
// sleep), and stops the server on destruction.
#include <libsumo/libtraci.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "core/runtime_failure.hpp"
#include "sumo_bridge/sumo_backend.ipp"

namespace sd {
namespace {

int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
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

// True when some socket listens on `port` (read from /proc, without connecting: the
// server accepts exactly one client, which must be libtraci).
// Also true when /proc/net cannot be read: libtraci's own connect retries then take over.
bool Listening(int port) {
  bool readable = false;
  for (const char* path : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(path);
    readable = readable || in.good();
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      unsigned local_port = 0, state = 0;
      char addr[80];
      if (std::sscanf(line.c_str(), "%*d: %79[0-9A-Fa-f]:%x %*s %x", addr, &local_port, &state) == 3 &&
          static_cast<int>(local_port) == port && state == 0x0A)
        return true;
    }
  }
  return !readable;
}

struct TraciApi {
  static constexpr const char* kName = "libtraci";
  using Simulation = libtraci::Simulation;
  using Vehicle = libtraci::Vehicle;
  using VehicleType = libtraci::VehicleType;
  using Person = libtraci::Person;
  using Route = libtraci::Route;
  using TrafficLight = libtraci::TrafficLight;
  // One server and one labelled libtraci connection per backend, so several libtraci
  // simulations can run in one process (each call first activates its own connection).
  struct Connection {
    bool running = false;
    pid_t server = -1;
    std::string label;
  };

  static void Start(const std::vector<std::string>& args, Connection& c) {
    const int port = FreePort();
    std::vector<std::string> cmd = args;
    cmd.push_back("--remote-port");
    cmd.push_back(std::to_string(port));
    cmd.push_back("--num-clients");
    cmd.push_back("1");
    c.server = fork();
    if (c.server == 0) {
      std::vector<char*> argv;
      for (auto& a : cmd) argv.push_back(a.data());
      argv.push_back(nullptr);
      setenv("SUMO_HOME", "/usr/share/sumo", 0);
      execvp("sumo", argv.data());
      _exit(127);
    }
    if (c.server < 0) throw RuntimeFailure("libtraci backend: cannot fork the sumo server");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!Listening(port)) {
      int status = 0;
      if (waitpid(c.server, &status, WNOHANG) == c.server) {
        c.server = -1;
        throw RuntimeFailure(
            "libtraci backend: the sumo server exited before listening (is 'sumo' on PATH? run the printed "
            "options by hand to see SUMO's error)");
      }
      if (std::chrono::steady_clock::now() > deadline) {
        kill(c.server, SIGKILL);
        waitpid(c.server, nullptr, 0);
        c.server = -1;
        throw RuntimeFailure("libtraci backend: the sumo server did not listen within 30 s");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    c.label = "sumodrive_" + std::to_string(port);
    Simulation::init(port, 60, "127.0.0.1", c.label);
    c.running = true;
  }

  static void Activate(const Connection& c) {
    if (c.running) Simulation::switchConnection(c.label);
  }

  static void Stop(Connection& c) {
    if (c.running) {
      try {
        Simulation::switchConnection(c.label);
        Simulation::close();
      } catch (...) {
      }
      c.running = false;
    }
    if (c.server > 0) {
      for (int i = 0; i < 200; ++i) {
        if (waitpid(c.server, nullptr, WNOHANG) == c.server) {
          c.server = -1;
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      kill(c.server, SIGKILL);
      waitpid(c.server, nullptr, 0);
      c.server = -1;
    }
  }
};

}  // namespace

std::unique_ptr<TrafficSim> MakeTraciSim(const std::string& net_file, const TrafficConfig& config) {
  return std::make_unique<SumoBackend<TraciApi>>(net_file, config);
}

}  // namespace sd
