// Tests for core/vehicle_dynamics against textbook formulas: braking distance, kinematic
// and understeer turning radius, acceleration and top speed, steering rate, robustness
// and determinism.
#include "core/vehicle_dynamics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sd {
namespace {

constexpr double kG = 9.81;
constexpr double kDt = 0.1;

EgoState AtSpeed(double v) {
  EgoState e;
  e.vx = v;
  return e;
}

// Holds `speed` with a gentle proportional throttle (no brake) while steering `steer`.
EgoState HoldSpeed(const VehicleParams& p, double speed, double steer, double seconds) {
  EgoState e = AtSpeed(speed);
  const int ticks = static_cast<int>(seconds / kDt);
  for (int i = 0; i < ticks; ++i) {
    const double err = speed - e.vx;
    EgoControl c;
    c.steer = steer;
    c.throttle = std::clamp(0.05 + 0.3 * err, 0.0, 1.0);
    EXPECT_TRUE(StepVehicle(p, c, kDt, e));
  }
  return e;
}

TEST(VehicleDynamics, ZeroInputStaysStill) {
  const VehicleParams p = DefaultSedan();
  EgoState e;
  e.pose = {12.5, -3.0, 0.4};
  const EgoState start = e;
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(StepVehicle(p, EgoControl{}, kDt, e));
  EXPECT_EQ(e.pose.x, start.pose.x);
  EXPECT_EQ(e.pose.y, start.pose.y);
  EXPECT_EQ(e.pose.yaw, start.pose.yaw);
  EXPECT_EQ(e.vx, 0.0);
  EXPECT_EQ(e.vy, 0.0);
  EXPECT_EQ(e.yaw_rate, 0.0);
}

TEST(VehicleDynamics, BrakesNeverPushBackward) {
  const VehicleParams p = DefaultSedan();
  EgoState e = AtSpeed(1.0);
  EgoControl brake;
  brake.brake = 1.0;
  brake.throttle = 0.3;  // engine force below the brake force
  double x_max = 0;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(StepVehicle(p, brake, kDt, e));
    EXPECT_GE(e.vx, 0.0);
    EXPECT_GE(e.pose.x, x_max - 1e-12);  // never moves back
    x_max = std::max(x_max, e.pose.x);
  }
  EXPECT_EQ(e.vx, 0.0);
  EXPECT_NEAR(e.ax, 0.0, 1e-12);  // held at rest
}

TEST(VehicleDynamics, BrakingDistanceMatchesKinematics) {
  const VehicleParams p = DefaultSedan();
  const double v0 = 10.0, m = p.mass;
  const double brake = std::min(p.max_brake_force, p.friction * m * kG);
  const double roll = p.rolling_resistance * m * kG;
  const double drag0 = 0.5 * p.air_density * p.drag_area * v0 * v0;
  const double d_long = v0 * v0 / (2 * (brake + roll) / m);           // no drag
  const double d_short = v0 * v0 / (2 * (brake + roll + drag0) / m);  // drag at v0 all along
  EgoState e = AtSpeed(v0);
  EgoControl c;
  c.brake = 1.0;
  int ticks = 0;
  while (e.vx > 0 && ticks < 100) {
    ASSERT_TRUE(StepVehicle(p, c, kDt, e));
    ++ticks;
  }
  EXPECT_EQ(e.vx, 0.0);
  const double d = e.pose.x;
  EXPECT_GT(d, d_short * 0.99);
  EXPECT_LT(d, d_long * 1.01);
  EXPECT_NEAR(d, v0 * v0 / (2 * 8.0), 0.05 * 6.25);  // 8 m/s^2 braking for the default sedan
  EXPECT_NEAR(ticks * kDt, v0 / ((brake + roll) / m), 0.1 + 1e-9);
}

TEST(VehicleDynamics, FrictionCapsBraking) {
  VehicleParams p = DefaultSedan();
  p.friction = 0.4;  // wet: 0.4 g < 8 m/s^2 of the brakes
  EgoState e = AtSpeed(10.0);
  EgoControl c;
  c.brake = 1.0;
  for (int i = 0; i < 100 && e.vx > 0; ++i) ASSERT_TRUE(StepVehicle(p, c, kDt, e));
  const double a_no_drag = 0.4 * kG + p.rolling_resistance * kG;
  EXPECT_NEAR(e.pose.x, 100.0 / (2 * a_no_drag), 0.03 * 100.0 / (2 * a_no_drag));
}

TEST(VehicleDynamics, LowSpeedRadiusIsKinematic) {
  const VehicleParams p = DefaultSedan();
  const EgoState e = HoldSpeed(p, 2.0, 0.5, 20.0);
  const double delta = 0.5 * p.max_steer;
  EXPECT_NEAR(e.steer_angle, delta, 1e-12);
  const double lr = p.wheelbase - p.cg_to_front;
  // Radius of the rear-axle path: L / tan(delta) for a kinematic bicycle.
  const double r_rear = std::hypot(e.vx, e.vy - lr * e.yaw_rate) / std::abs(e.yaw_rate);
  const double expected = p.wheelbase / std::tan(delta);
  EXPECT_NEAR(r_rear, expected, 0.01 * expected);
  EXPECT_NEAR(e.vx, 2.0, 0.1);
  EXPECT_GT(e.yaw_rate, 0.0);  // + steer turns left
}

TEST(VehicleDynamics, HighSpeedRadiusFollowsUndersteerGradient) {
  const VehicleParams p = DefaultSedan();
  const double v = 15.0, steer = 0.05;
  const EgoState e = HoldSpeed(p, v, steer, 30.0);
  const double L = p.wheelbase, lf = p.cg_to_front, lr = L - lf;
  // delta = L/R + K a_y with K = (m/L)(lr/Cf - lf/Cr)  =>  R = (L + K v^2) / delta.
  const double K = p.mass / L * (lr / p.cornering_stiffness_front - lf / p.cornering_stiffness_rear);
  const double speed = e.speed();
  const double r = speed / std::abs(e.yaw_rate);
  const double delta = e.steer_angle;
  const double expected = (L + K * speed * speed) / delta;
  EXPECT_NEAR(r, expected, 0.05 * expected);
  EXPECT_GT(std::abs(r - L / delta), 0.15 * expected);  // distinguishable from kinematic
  EXPECT_NEAR(e.ay, speed * speed / r, 0.05 * speed * speed / r);
}

TEST(VehicleDynamics, ThrottleAcceleratesAndTopSpeedBounded) {
  const VehicleParams p = DefaultSedan();
  EgoState e;
  EgoControl c;
  c.throttle = 1.0;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(StepVehicle(p, c, kDt, e));
  const double a_max = p.max_engine_force / p.mass;
  const double a_min = a_max - p.rolling_resistance * kG - 0.5 * p.air_density * p.drag_area * a_max * a_max / p.mass;
  EXPECT_GT(e.vx, a_min * 1.0 * 0.99);
  EXPECT_LT(e.vx, a_max * 1.0);
  EXPECT_GT(e.ax, 0.0);
  // Top speed: max_power / v = drag + rolling resistance.
  double lo = 1, hi = 200;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (lo + hi);
    const double resist = 0.5 * p.air_density * p.drag_area * m * m + p.rolling_resistance * p.mass * kG;
    (p.max_power / m > resist ? lo : hi) = m;
  }
  double prev = e.vx;
  for (int i = 0; i < 1200; ++i) {
    ASSERT_TRUE(StepVehicle(p, c, kDt, e));
    EXPECT_GE(e.vx, prev - 1e-12);
    prev = e.vx;
  }
  EXPECT_LT(e.vx, lo);
  EXPECT_GT(e.vx, 0.8 * lo);
  EXPECT_EQ(e.gear, 5);
}

TEST(VehicleDynamics, SteeringRateLimited) {
  const VehicleParams p = DefaultSedan();
  EgoState e = AtSpeed(5.0);
  EgoControl c;
  c.steer = 1.0;
  c.throttle = 0.2;
  double prev = 0;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(StepVehicle(p, c, kDt, e));
    EXPECT_LE(e.steer_angle - prev, p.max_steer_rate * kDt + 1e-12);
    prev = e.steer_angle;
  }
  EXPECT_NEAR(e.steer_angle, p.max_steer, 1e-12);
  c.steer = -1.0;
  ASSERT_TRUE(StepVehicle(p, c, kDt, e));
  EXPECT_NEAR(e.steer_angle, p.max_steer - p.max_steer_rate * kDt, 1e-12);
  EXPECT_EQ(e.control.steer, -1.0);
  EXPECT_EQ(e.control.throttle, 0.2);
}

TEST(VehicleDynamics, StableAtHighSpeedWithFiveSubsteps) {
  VehicleParams coarse = DefaultSedan();
  VehicleParams fine = coarse;
  fine.substeps = 100;
  EgoState a = AtSpeed(30.0), b = AtSpeed(30.0);
  for (int i = 0; i < 50; ++i) {  // lane-change-like steering
    EgoControl c;
    c.steer = 0.1 * std::sin(0.5 * i);
    c.throttle = 0.3;
    ASSERT_TRUE(StepVehicle(coarse, c, kDt, a));
    ASSERT_TRUE(StepVehicle(fine, c, kDt, b));
  }
  EXPECT_NEAR(a.pose.x, b.pose.x, 0.05);
  EXPECT_NEAR(a.pose.y, b.pose.y, 0.05);
  // Steering is rate-limited per sub-step, so a small first-order difference remains.
  EXPECT_NEAR(a.yaw_rate, b.yaw_rate, 0.01 * std::abs(b.yaw_rate));
  EXPECT_NEAR(a.vy, b.vy, 0.02 * std::abs(b.vy));
  EXPECT_GT(std::abs(b.yaw_rate), 0.1);  // the manoeuvre really turned
}

EgoState RandomDrive(std::uint64_t seed, int ticks, double v0, bool* ok) {
  const VehicleParams p = DefaultSedan();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  EgoState e = AtSpeed(v0);
  *ok = true;
  for (int i = 0; i < ticks; ++i) {
    EgoControl c;
    c.throttle = u(rng);
    c.brake = u(rng) < 0.3 ? u(rng) : 0.0;
    c.steer = 2.0 * u(rng) - 1.0;
    if (!StepVehicle(p, c, kDt, e)) *ok = false;
    if (!std::isfinite(e.pose.x) || !std::isfinite(e.vx) || e.vx < 0 || e.speed() > 80) *ok = false;
  }
  return e;
}

TEST(VehicleDynamics, RandomControlsStayFinite) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    bool ok = false;
    RandomDrive(seed, 2000, 30.0 * static_cast<double>(seed - 1) / 2, &ok);
    EXPECT_TRUE(ok) << "seed " << seed;
  }
}

TEST(VehicleDynamics, DeterministicBitForBit) {
  bool ok1 = false, ok2 = false;
  const EgoState a = RandomDrive(99, 500, 10.0, &ok1);
  const EgoState b = RandomDrive(99, 500, 10.0, &ok2);
  EXPECT_TRUE(ok1 && ok2);
  EXPECT_EQ(a.pose.x, b.pose.x);
  EXPECT_EQ(a.pose.y, b.pose.y);
  EXPECT_EQ(a.pose.yaw, b.pose.yaw);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.yaw_rate, b.yaw_rate);
  EXPECT_EQ(a.steer_angle, b.steer_angle);
}

TEST(VehicleDynamics, NonFiniteLeavesStateUnchanged) {
  const VehicleParams p = DefaultSedan();
  EgoState e = AtSpeed(5.0);
  e.pose = {1, 2, 0.3};
  const EgoState before = e;
  EgoControl c;
  c.throttle = std::nan("");
  EXPECT_FALSE(StepVehicle(p, c, kDt, e));
  EXPECT_EQ(e.pose.x, before.pose.x);
  EXPECT_EQ(e.vx, before.vx);
  EXPECT_EQ(e.steer_angle, before.steer_angle);
  EXPECT_FALSE(StepVehicle(p, EgoControl{}, 0.0, e));
}

TEST(VehicleDynamics, PoseIsBoxCentre) {
  VehicleParams p = DefaultSedan();
  p.cg_to_box_center = 0.5;
  EgoState e = AtSpeed(3.0);
  e.pose = {0, 0, 0};
  EgoControl c;
  c.steer = 1.0;
  c.throttle = 0.2;
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(StepVehicle(p, c, kDt, e));
  // The box centre's velocity includes the yaw rate times the lever arm; compare one step
  // of the CG (pose - 0.5 forward) with the state's own velocity.
  const Vec2 cg0 = e.pose.position() - 0.5 * e.pose.forward();
  const EgoState before = e;
  ASSERT_TRUE(StepVehicle(p, c, 0.001, e));
  const Vec2 cg1 = e.pose.position() - 0.5 * e.pose.forward();
  const Vec2 v_map = (cg1 - cg0) / 0.001;
  const Vec2 v_expect = before.vx * before.pose.forward() + before.vy * before.pose.left();
  EXPECT_NEAR(v_map.x(), v_expect.x(), 0.02);
  EXPECT_NEAR(v_map.y(), v_expect.y(), 0.02);
}

}  // namespace
}  // namespace sd
