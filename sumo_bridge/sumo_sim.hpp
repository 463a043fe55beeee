// Factory of the SUMO TrafficSim backends: "libsumo" (in process, default; one per
// process, a second one is refused) and "libtraci" (a `sumo --remote-port` server on
// 127.0.0.1 with a free port, started and stopped by the backend). Both run the same code
// (sumo_backend.ipp), so they give the same episode for the same seed.
#pragma once

#include <memory>
#include <string>

#include "core/traffic_sim.hpp"

namespace sd {

// Reads `net_file` (ConfigError on a missing or garbled net) and prepares a backend; SUMO
// itself starts at the first Reset.
std::unique_ptr<TrafficSim> MakeTrafficSim(const std::string& net_file, const TrafficConfig& config);

}  // namespace sd
