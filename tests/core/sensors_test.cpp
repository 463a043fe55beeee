// Tests for core/sensors: exact without noise, right noise statistics, seeded repeatability.
#include "core/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sd {
namespace {

constexpr const char* kUtm32 = "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";

EgoState MakeEgo() {
  EgoState e;
  e.pose = {120.5, -40.25, 0.8};
  e.vx = 7.5;
  e.vy = 0.2;
  e.yaw_rate = 0.15;
  e.ax = 1.25;
  e.ay = -0.5;
  return e;
}

GeoReference MakeGeo() {
  GeoReference g;
  g.Set({-689000.0, -5333000.0}, kUtm32);
  return g;
}

TEST(Sensors, ZeroNoiseIsExact) {
  const GeoReference geo = MakeGeo();
  const EgoState e = MakeEgo();
  std::mt19937_64 rng(1);
  const SensorNoise none;
  const GnssReading g = ReadGnss(geo, e, none, rng);
  const LatLon ll = geo.ToGeo(e.pose.position());
  EXPECT_EQ(g.geo.lat, ll.lat);
  EXPECT_EQ(g.geo.lon, ll.lon);
  EXPECT_EQ(g.altitude, 0.0);
  const ImuReading imu = ReadImu(e, none, rng);
  EXPECT_EQ(imu.accel_x, 1.25);
  EXPECT_EQ(imu.accel_y, -0.5);
  EXPECT_EQ(imu.accel_z, 9.81);
  EXPECT_EQ(imu.gyro_z, 0.15);
  EXPECT_EQ(imu.compass, 0.8);
  EXPECT_EQ(ReadSpeedometer(e, none, rng), std::hypot(7.5, 0.2));
}

// Sample mean and std of n draws of f().
template <class F>
std::pair<double, double> Stats(int n, F f) {
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = f();
    s += v;
    s2 += v * v;
  }
  const double mean = s / n;
  return {mean, std::sqrt(s2 / n - mean * mean)};
}

TEST(Sensors, NoiseStdIsStatisticallyRight) {
  const EgoState e = MakeEgo();
  SensorNoise noise;
  noise.accel_std = 0.3;
  noise.gyro_std = 0.02;
  noise.compass_std = 0.05;
  noise.speed_std = 0.5;
  noise.gnss_position_std = 2.0;
  std::mt19937_64 rng(42);
  constexpr int kN = 20000;  // std of the std estimate ~ 0.5 %; 3 % tolerance
  auto [am, as] = Stats(kN, [&] { return ReadImu(e, noise, rng).accel_x - e.ax; });
  EXPECT_NEAR(am, 0.0, 0.3 * 0.03);
  EXPECT_NEAR(as, 0.3, 0.3 * 0.03);
  auto [gm, gs] = Stats(kN, [&] { return ReadImu(e, noise, rng).gyro_z - e.yaw_rate; });
  EXPECT_NEAR(gs, 0.02, 0.02 * 0.03);
  auto [cm, cs] = Stats(kN, [&] { return ReadImu(e, noise, rng).compass - e.pose.yaw; });
  EXPECT_NEAR(cs, 0.05, 0.05 * 0.03);
  auto [sm, ss] = Stats(kN, [&] { return ReadSpeedometer(e, noise, rng) - e.speed(); });
  EXPECT_NEAR(sm, 0.0, 0.5 * 0.03);
  EXPECT_NEAR(ss, 0.5, 0.5 * 0.03);
  // GNSS: noise is in metres before conversion; map the reading back to metres.
  const GeoReference geo = MakeGeo();
  double sx = 0, sx2 = 0, sy2 = 0;
  constexpr int kG = 4000;
  for (int i = 0; i < kG; ++i) {
    const Vec2 p = geo.FromGeo(ReadGnss(geo, e, noise, rng).geo) - e.pose.position();
    sx += p.x();
    sx2 += p.x() * p.x();
    sy2 += p.y() * p.y();
  }
  EXPECT_NEAR(sx / kG, 0.0, 0.15);
  EXPECT_NEAR(std::sqrt(sx2 / kG), 2.0, 2.0 * 0.06);
  EXPECT_NEAR(std::sqrt(sy2 / kG), 2.0, 2.0 * 0.06);
}

TEST(Sensors, SameSeedSameReadings) {
  const GeoReference geo = MakeGeo();
  const EgoState e = MakeEgo();
  SensorNoise noise;
  noise.accel_std = 0.3;
  noise.gnss_position_std = 1.0;
  noise.gnss_altitude_std = 0.5;
  noise.speed_std = 0.1;
  std::mt19937_64 a(7), b(7), c(8);
  for (int i = 0; i < 50; ++i) {
    const GnssReading ga = ReadGnss(geo, e, noise, a), gb = ReadGnss(geo, e, noise, b);
    const GnssReading gc = ReadGnss(geo, e, noise, c);
    EXPECT_EQ(ga.geo.lat, gb.geo.lat);
    EXPECT_EQ(ga.geo.lon, gb.geo.lon);
    EXPECT_EQ(ga.altitude, gb.altitude);
    EXPECT_NE(ga.geo.lat, gc.geo.lat);
    EXPECT_EQ(ReadImu(e, noise, a).accel_x, ReadImu(e, noise, b).accel_x);
    EXPECT_EQ(ReadSpeedometer(e, noise, a), ReadSpeedometer(e, noise, b));
  }
}

}  // namespace
}  // namespace sd
