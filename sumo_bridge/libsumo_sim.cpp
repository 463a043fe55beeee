// The libsumo (in-process) backend. libsumo keeps one simulation per process in global
// state, and a second Simulation::start silently destroys the first: the process-wide
// guard below (the project's one piece of global mutable state) refuses a second one.
#include <libsumo/libsumo.h>

#include <atomic>

#include "sumo_bridge/sumo_backend.ipp"

namespace sd {
namespace {

std::atomic<bool> g_libsumo_claimed{false};  // one libsumo simulation per process

struct LibsumoApi {
  static constexpr const char* kName = "libsumo";
  // Background vehicles by direct getters each tick (in process they are cheaper than
  // variable subscriptions, whose results libsumo wraps and copies per vehicle and variable).
  static constexpr bool kDirectReads = true;
  using Simulation = libsumo::Simulation;
  using Vehicle = libsumo::Vehicle;
  using VehicleType = libsumo::VehicleType;
  using Person = libsumo::Person;
  using Route = libsumo::Route;
  using TrafficLight = libsumo::TrafficLight;
  struct Connection {
    bool running = false;
  };
  static void Start(const std::vector<std::string>& args, Connection& c) {
    Simulation::start(args);
    c.running = true;
  }
  static void Activate(const Connection&) {}  // one simulation per process: always active
  static void Stop(Connection& c) {
    if (c.running) {
      try {
        Simulation::close();
      } catch (...) {
      }
    }
    c.running = false;
  }
};

class LibsumoSim final : public TrafficSim {
 public:
  LibsumoSim(const std::string& net_file, const TrafficConfig& config) {
    bool expected = false;
    if (!g_libsumo_claimed.compare_exchange_strong(expected, true))
      throw ConfigError("", "traffic.backend",
                        "a libsumo simulation already runs in this process and libsumo allows only one",
                        "reuse it (reset it per episode), use backend 'libtraci', or run one env per process");
    try {
      impl_ = std::make_unique<SumoBackend<LibsumoApi>>(net_file, config);
    } catch (...) {
      g_libsumo_claimed = false;
      throw;
    }
  }
  ~LibsumoSim() override {
    impl_.reset();
    g_libsumo_claimed = false;
  }
  const RoadMap& map() const override { return impl_->map(); }
  std::shared_ptr<const TownModel> town() const override { return impl_->town(); }
  const char* backend_name() const override { return impl_->backend_name(); }
  void Reset(std::uint64_t seed, const sd::Route& route, const EgoState& ego) override {
    impl_->Reset(seed, route, ego);
  }
  void SetEgo(const EgoState& ego, double s) override { impl_->SetEgo(ego, s); }
  void Step() override { impl_->Step(); }
  double SimSeconds() override { return impl_->SimSeconds(); }
  void Read(WorldState& world) override { impl_->Read(world); }
  void SetPopulation(int v, int p) override { impl_->SetPopulation(v, p); }
  void Population(int* v, int* p) override { impl_->Population(v, p); }
  std::vector<std::string> FindRoute(const std::string& a, const std::string& b) override {
    return impl_->FindRoute(a, b);
  }

 private:
  std::unique_ptr<SumoBackend<LibsumoApi>> impl_;
};

}  // namespace

std::unique_ptr<TrafficSim> MakeLibsumoSim(const std::string& net_file, const TrafficConfig& config) {
  return std::make_unique<LibsumoSim>(net_file, config);
}

}  // namespace sd
