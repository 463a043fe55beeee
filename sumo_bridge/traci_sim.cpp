// The libtraci backend: starts `sumo --remote-port P` as a child process listening on
// 127.0.0.1 only (sumo_bridge/sumo_server.hpp), connects once the port listens (no libtraci
// start() with its 1 s retry sleep), and stops the server on destruction. A server that dies
// mid-run is a RuntimeFailure saying how it died, with its last output (SumoServerDied, with
// the signal, when a signal ended it).
#include <libsumo/libtraci.h>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "sumo_bridge/sumo_backend.ipp"
#include "sumo_bridge/sumo_server.hpp"
#include "sumo_bridge/sumo_server_died.hpp"

namespace sd {
namespace {

struct TraciApi {
  static constexpr const char* kName = "libtraci";
  // Background vehicles by variable subscriptions (they come with the step's reply, one
  // message, where direct getters would be a round trip each).
  static constexpr bool kDirectReads = false;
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
    SumoServer server;
    std::string label;
  };

  static void Start(const std::vector<std::string>& args, Connection& c) {
    c.server = StartSumoServer(args);
    c.label = "sumodrive_" + std::to_string(c.server.port);
    try {
      // --num-clients 1: SUMO serves the first client and closes its port, so a connection
      // that some other local process made first makes this one fail here, never share.
      Simulation::init(c.server.port, 60, "127.0.0.1", c.label);
    } catch (const std::exception& e) {
      const std::string what = DescribeSumoServer(c.server);
      StopSumoServer(c.server, 0);
      throw RuntimeFailure("libtraci backend: cannot connect to its own sumo server on 127.0.0.1:" +
                           std::to_string(c.server.port) + " (" + e.what() + "); " + what);
    }
    c.running = true;
  }

  static void Activate(const Connection& c) {
    if (c.running) Simulation::switchConnection(c.label);
  }

  // Runs one step of the backend; a lost connection becomes a RuntimeFailure saying how the
  // server ended (instead of tcpip's "recvAndCheck @ recv: peer shutdown").
  template <class Fn>
  static auto Guard(Connection& c, Fn&& fn) -> decltype(fn()) {
    try {
      return fn();
    } catch (const libsumo::TraCIException&) {
      throw;
    } catch (const ConfigError&) {
      throw;
    } catch (const RuntimeFailure&) {
      throw;
    } catch (const std::runtime_error& e) {
      if (c.server.pid <= 0 && !c.running) throw;
      c.running = false;  // the connection is gone; Stop only reaps the server
      const std::string what = DescribeSumoServer(c.server) + "\n  (libtraci: " + e.what() + ")";
      if (c.server.end_signal != 0) throw SumoServerDied(what, c.server.end_signal);
      throw RuntimeFailure(what);
    }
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
    StopSumoServer(c.server);
  }
};

}  // namespace

std::unique_ptr<TrafficSim> MakeTraciSim(const std::string& net_file, const TrafficConfig& config) {
  return std::make_unique<SumoBackend<TraciApi>>(net_file, config);
}

}  // namespace sd
