// Ego sensors with configurable Gaussian noise: GNSS (lat/lon/alt), IMU (accelerometer,
// gyroscope, compass) and speedometer. Each draws from the generator it is given, so the
// same seed gives the same readings.
#pragma once

#include <random>

#include "core/geo_reference.hpp"
#include "core/world_state.hpp"

namespace sd {

struct SensorNoise {
  double gnss_position_std = 0.0;  // m, horizontal, per axis
  double gnss_altitude_std = 0.0;  // m
  double accel_std = 0.0;          // m/s^2
  double gyro_std = 0.0;           // rad/s
  double compass_std = 0.0;        // rad
  double speed_std = 0.0;          // m/s
};

struct GnssReading {
  LatLon geo;
  double altitude = 0;
};
struct ImuReading {
  double accel_x = 0, accel_y = 0, accel_z = 9.81;  // m/s^2, ego frame
  double gyro_z = 0;                                // rad/s
  double compass = 0;                               // rad, heading CCW from east (map +x)
};

GnssReading ReadGnss(const GeoReference& geo, const EgoState& ego, const SensorNoise& noise, std::mt19937_64& rng);
ImuReading ReadImu(const EgoState& ego, const SensorNoise& noise, std::mt19937_64& rng);
double ReadSpeedometer(const EgoState& ego, const SensorNoise& noise, std::mt19937_64& rng);

}  // namespace sd
