// Ego-vehicle dynamics: a dynamic bicycle model (linear tyres saturated by each axle's
// friction circle, power-limited engine, brakes, drag, rolling resistance) blended into a
// kinematic bicycle at low speed, integrated with RK4 in `substeps` sub-steps per tick.
// Internal state is at the centre of gravity: x, y (m, map frame), yaw (rad), vx, vy
// (m/s, ego frame), r (rad/s). The EgoState pose is the bounding-box centre.
#include "core/vehicle_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace sd {

VehicleParams DefaultSedan() { return VehicleParams{}; }

namespace {

constexpr double kGravity = 9.81;       // m/s^2
constexpr double kKinematicTau = 0.05;  // s, relaxation of vy, r onto the kinematic constraint
constexpr double kMinSlipSpeed = 1.0;   // m/s, floor of vx in the slip-angle denominators

struct State {
  double x = 0, y = 0, yaw = 0;  // CG, m / rad, map frame
  double vx = 0, vy = 0, r = 0;  // m/s ego frame, rad/s

  State operator+(const State& o) const { return {x + o.x, y + o.y, yaw + o.yaw, vx + o.vx, vy + o.vy, r + o.r}; }
  State operator*(double k) const { return {x * k, y * k, yaw * k, vx * k, vy * k, r * k}; }
  bool finite() const {
    return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw) && std::isfinite(vx) && std::isfinite(vy) &&
           std::isfinite(r);
  }
};

// Pedal inputs held constant over one sub-step.
struct Inputs {
  double throttle = 0, brake = 0;  // [0, 1]
  double steer = 0;                // rad, front wheel
};

// Time derivative of the state under the blended model.
State Derivative(const VehicleParams& p, const State& s, const Inputs& in) {
  const double m = p.mass;
  const double L = p.wheelbase;
  const double lf = p.cg_to_front;
  const double lr = L - lf;
  const double delta = in.steer;
  const double speed = std::hypot(s.vx, s.vy);

  // Static axle loads (N) and their friction limits.
  const double fz_f = m * kGravity * lr / L;
  const double fz_r = m * kGravity * lf / L;
  const double cap_f = p.friction * fz_f, cap_r = p.friction * fz_r;

  // Longitudinal forces (N). Tyre force = engine - brake, capped by friction, split by load.
  const double engine = in.throttle * std::min(p.max_engine_force, p.max_power / std::max(speed, 1.0));
  const double brake = in.brake * p.max_brake_force;
  const double roll = p.rolling_resistance * m * kGravity;
  const double drag = 0.5 * p.air_density * p.drag_area * s.vx * std::abs(s.vx);
  const double mu_total = cap_f + cap_r;
  double tyre_long = 0;  // N, along the body, + forward
  double body_long = 0;  // N, tyre force minus drag and rolling resistance
  if (s.vx > 0) {
    tyre_long = std::clamp(engine - brake, -mu_total, mu_total);
    body_long = tyre_long - drag - roll;
  } else {
    // Standing (or numerically just below zero): brakes and rolling resistance hold the car
    // like static friction; they never push it backwards. There is no reverse gear.
    tyre_long = std::clamp(engine - brake, 0.0, mu_total);
    body_long = std::max(0.0, tyre_long - roll) - drag;
  }
  const double fx_f = tyre_long * lr / L, fx_r = tyre_long * lf / L;
  const double resist = body_long - tyre_long;  // drag + rolling on the body (<= 0 when moving)

  State d;
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  d.x = s.vx * c - s.vy * sn;
  d.y = s.vx * sn + s.vy * c;
  d.yaw = s.r;

  const double span = p.blend_speed_high - p.blend_speed_low;
  const double w =
      span > 0 ? std::clamp((s.vx - p.blend_speed_low) / span, 0.0, 1.0) : (s.vx >= p.blend_speed_high ? 1.0 : 0.0);

  // Kinematic bicycle: vx driven by the net force; vy, r relax onto their kinematic values.
  const double tan_d = std::tan(delta);
  const double vx_pos = std::max(s.vx, 0.0);
  const double kin_vx_dot = body_long / m;
  const double kin_vy_dot = (vx_pos * lr * tan_d / L - s.vy) / kKinematicTau;
  const double kin_r_dot = (vx_pos * tan_d / L - s.r) / kKinematicTau;

  double dyn_vx_dot = 0, dyn_vy_dot = 0, dyn_r_dot = 0;
  if (w > 0) {
    const double u = std::max(s.vx, kMinSlipSpeed);
    const double alpha_f = delta - std::atan2(s.vy + lf * s.r, u);
    const double alpha_r = -std::atan2(s.vy - lr * s.r, u);
    // Friction circle per axle: what longitudinal force leaves for lateral grip.
    const double lat_f = std::sqrt(std::max(0.0, cap_f * cap_f - fx_f * fx_f));
    const double lat_r = std::sqrt(std::max(0.0, cap_r * cap_r - fx_r * fx_r));
    const double fy_f = std::clamp(p.cornering_stiffness_front * alpha_f, -lat_f, lat_f);
    const double fy_r = std::clamp(p.cornering_stiffness_rear * alpha_r, -lat_r, lat_r);
    const double cd = std::cos(delta), sd = std::sin(delta);
    const double front_x = fx_f * cd - fy_f * sd;  // body frame
    const double front_y = fx_f * sd + fy_f * cd;
    dyn_vx_dot = (front_x + fx_r + resist) / m + s.vy * s.r;
    dyn_vy_dot = (front_y + fy_r) / m - s.vx * s.r;
    dyn_r_dot = (lf * front_y - lr * fy_r) / p.yaw_inertia;
  }
  d.vx = w * dyn_vx_dot + (1 - w) * kin_vx_dot;
  d.vy = w * dyn_vy_dot + (1 - w) * kin_vy_dot;
  d.r = w * dyn_r_dot + (1 - w) * kin_r_dot;
  return d;
}

// One RK4 step of h seconds; the wheel angle ramps linearly from steer0 to steer1.
State Rk4(const VehicleParams& p, const State& s, Inputs in, double steer0, double steer1, double h) {
  in.steer = steer0;
  const State k1 = Derivative(p, s, in);
  in.steer = 0.5 * (steer0 + steer1);
  const State k2 = Derivative(p, s + k1 * (0.5 * h), in);
  const State k3 = Derivative(p, s + k2 * (0.5 * h), in);
  in.steer = steer1;
  const State k4 = Derivative(p, s + k3 * h, in);
  return s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
}

int GearFor(const VehicleParams& p, double speed) {
  int gear = 1;
  for (double up : p.gear_speeds) gear += speed > up ? 1 : 0;
  return gear;  // 1..5
}

}  // namespace

bool StepVehicle(const VehicleParams& params, const EgoControl& control, double dt, EgoState& ego) {
  if (!(dt > 0) || !std::isfinite(dt)) return false;
  const int n = std::max(1, params.substeps);
  const double h = dt / n;

  EgoControl applied;
  applied.throttle = std::clamp(control.throttle, 0.0, 1.0);
  applied.brake = std::clamp(control.brake, 0.0, 1.0);
  applied.steer = std::clamp(control.steer, -1.0, 1.0);
  const double target = applied.steer * params.max_steer;  // rad
  const double max_step = params.max_steer_rate * h;       // rad per sub-step

  // Box centre -> centre of gravity.
  State s;
  const Vec2 cg = ego.pose.position() - params.cg_to_box_center * ego.pose.forward();
  s.x = cg.x();
  s.y = cg.y();
  s.yaw = ego.pose.yaw;
  s.vx = ego.vx;
  s.vy = ego.vy;
  s.r = ego.yaw_rate;
  double steer = ego.steer_angle;

  Inputs in{applied.throttle, applied.brake, steer};
  for (int i = 0; i < n; ++i) {
    const double steer0 = steer;
    steer += std::clamp(target - steer, -max_step, max_step);
    s = Rk4(params, s, in, steer0, steer, h);
    if (!s.finite()) return false;
    if (s.vx < 0) {  // no reverse: a stop ends the motion
      s.vx = 0;
      s.vy = 0;
      s.r = 0;
    }
  }
  // Ego-frame accelerations at the end of the tick, as an accelerometer reads them.
  in.steer = steer;
  const State d = Derivative(params, s, in);
  const double ax = d.vx - s.vy * s.r;
  const double ay = d.vy + s.vx * s.r;
  if (!s.finite() || !std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(steer)) {
    return false;
  }

  s.yaw = WrapAngle(s.yaw);
  const Pose2 cg_pose{s.x, s.y, s.yaw};
  const Vec2 centre = cg_pose.position() + params.cg_to_box_center * cg_pose.forward();
  ego.pose = {centre.x(), centre.y(), s.yaw};
  ego.vx = s.vx;
  ego.vy = s.vy;
  ego.yaw_rate = s.r;
  ego.ax = ax;
  ego.ay = ay;
  ego.steer_angle = steer;
  ego.gear = GearFor(params, std::hypot(s.vx, s.vy));
  ego.control = applied;
  return true;
}

}  // namespace sd
