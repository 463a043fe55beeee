#include "sumo_bridge/sumo_sim.hpp"

#include "core/config_error.hpp"

namespace sd {

std::unique_ptr<TrafficSim> MakeLibsumoSim(const std::string& net_file, const TrafficConfig& config);
std::unique_ptr<TrafficSim> MakeTraciSim(const std::string& net_file, const TrafficConfig& config);

std::unique_ptr<TrafficSim> MakeTrafficSim(const std::string& net_file, const TrafficConfig& config) {
  if (config.backend == "libsumo") return MakeLibsumoSim(net_file, config);
  if (config.backend == "libtraci") return MakeTraciSim(net_file, config);
  throw ConfigError("", "traffic.backend", "unknown backend '" + config.backend + "'",
                    "use 'libsumo' (in process) or 'libtraci' (sumo server)");
}

}  // namespace sd
