// Ego-vehicle dynamics: a dynamic bicycle model (linear tyre with friction-circle
// saturation, engine with power limit, brakes, aerodynamic drag, rolling resistance,
// steering limit and rate) blended into a kinematic bicycle at low speed, integrated with
// RK4 in sub-steps of one tick. State in the map frame; speeds in the ego frame.
#pragma once

#include "core/world_state.hpp"

namespace sd {

// All parameters SI. Defaults: a mid-size sedan.
struct VehicleParams {
  double mass = 1500;                        // kg
  double yaw_inertia = 2250;                 // kg m^2
  double wheelbase = 2.7;                    // m
  double cg_to_front = 1.2;                  // m (front axle to centre of gravity)
  double length = 4.6, width = 1.9;          // m, bounding box
  double cg_to_box_center = 0.0;             // m, box centre ahead of the CG
  double cornering_stiffness_front = 80000;  // N/rad per axle
  double cornering_stiffness_rear = 90000;   // N/rad per axle
  double friction = 1.0;                     // tyre-road friction coefficient
  double max_engine_force = 6000;            // N at the wheels
  double max_power = 110000;                 // W at the wheels
  double max_brake_force = 12000;            // N (capped by friction)
  double drag_area = 0.65;                   // Cd * A, m^2
  double air_density = 1.2;                  // kg/m^3
  double rolling_resistance = 0.012;         // dimensionless
  double max_steer = 0.61;                   // rad (35 deg), front wheel
  double max_steer_rate = 1.2;               // rad/s
  double blend_speed_low = 3.0;              // m/s: pure kinematic below
  double blend_speed_high = 6.0;             // m/s: pure dynamic above
  int substeps = 5;                          // RK4 sub-steps per tick
  double gear_speeds[4] = {6, 12, 18, 25};   // m/s upshift points of the automatic gearbox
};

VehicleParams DefaultSedan();

// Advances `ego` by dt seconds under `control` (throttle/brake in [0,1], steer in [-1,1]).
// Writes pose, vx, vy, yaw_rate, ax, ay, steer_angle, gear and control.
// Returns false (and leaves `ego` unchanged) if the integration produced a non-finite state.
bool StepVehicle(const VehicleParams& params, const EgoControl& control, double dt, EgoState& ego);

}  // namespace sd
