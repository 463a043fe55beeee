// The sumo command line every backend starts with (options measured in DEPENDENCIES.md),
// and the converters between SUMO's conventions and ours. Only sumo_bridge includes this.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/road_map.hpp"
#include "core/traffic_sim.hpp"

namespace sd {

// SUMO heading (degrees clockwise from north) -> ours (radians counter-clockwise from +x).
inline double SumoAngleToYaw(double deg) { return WrapAngle(kPi / 2 - DegToRad(deg)); }
inline double YawToSumoAngle(double yaw) {
  double deg = 90.0 - RadToDeg(yaw);
  deg = std::fmod(deg, 360.0);
  return deg < 0 ? deg + 360.0 : deg;
}

SignalState SumoSignalChar(char c);

// A time in s as SUMO's command line takes it: milliseconds, trailing zeros dropped ("0.1", "0.05").
std::string SumoSeconds(double seconds);

// `additional_file`: our additional files, comma-separated (after the scenario's own).
std::vector<std::string> SumoArgs(const std::string& net_file, const TrafficConfig& config, std::uint64_t seed,
                                  const std::string& additional_file);

}  // namespace sd
