// WorldState: everything that changes per tick (MuJoCo's "data" side), filled in a fixed
// order by the co-simulation tick: `ego` by the ego dynamics, `actors` and `stop_lines`
// (and `contact_actors`) by TrafficSim::Read, `weather` by the scenario. Positions are map frame (m, double),
// headings rad CCW from +x.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace sd {

// m: an actor whose box centre is farther than this from the ego's is never checked for
// contact (EpisodeMonitor's collision test); TrafficSim reads at least this far for the monitors.
inline constexpr double kContactCentreDistance = 10.0;

enum class ActorKind : std::uint8_t { Vehicle, Pedestrian };

struct Actor {
  int uid = -1;  // stable per episode (assigned by the TrafficSim), never reused
  ActorKind kind = ActorKind::Vehicle;
  Vec2 center{0, 0};                 // box centre, m, map frame
  double yaw = 0;                    // rad
  double length = 4.5, width = 1.8;  // m
  double speed = 0;                  // m/s along yaw
  bool braking = false;              // brake lights on
  int lane = -1;                     // vehicles: RoadMap lane the front is on (-1 unknown)
  double lane_s = 0;                 // vehicles: m of the front along that lane
  std::string id{};                  // the simulator's own id (SUMO's vehicle or person id)
  std::string type{};                // its vehicle or person type id (SUMO's vType)
  OrientedBox Box() const { return {center, yaw, 0.5 * length, 0.5 * width}; }
};

// A background vehicle anywhere in the simulation as SUMO reports it this tick (for the traffic
// side of a study: core/traffic_flow.hpp), not only the ones near the ego.
struct BackgroundVehicle {
  int uid = -1;          // stable per episode (its own numbering, not the Actor uid)
  double speed = 0;      // m/s
  double time_loss = 0;  // s, SUMO's time loss since it departed (VAR_TIMELOSS)
  int lane = -1;         // RoadMap lane it is on (-1 unknown)
};

enum class SignalState : std::uint8_t { None, Green, Yellow, Red };

// Control input of the ego car, as applied this tick.
struct EgoControl {
  double throttle = 0;  // [0, 1]
  double steer = 0;     // [-1, 1], + = left
  double brake = 0;     // [0, 1]
};

struct EgoState {
  Pose2 pose;                        // bounding-box centre, m / rad, map frame
  double vx = 0, vy = 0;             // m/s, ego frame (x forward, y left)
  double yaw_rate = 0;               // rad/s
  double ax = 0, ay = 0;             // m/s^2, ego frame (for the IMU)
  double steer_angle = 0;            // rad, front wheel
  int gear = 1;                      // 1..5 (automatic)
  double length = 4.6, width = 1.9;  // m
  EgoControl control;                // applied this tick
  double speed() const;              // |v|, m/s
  OrientedBox Box() const { return {pose.position(), pose.yaw, 0.5 * length, 0.5 * width}; }
};

// Weather and time of day (used by the camera renderer; carried here so the tick owns it).
struct Weather {
  double sun_altitude = 1.0;                                               // rad
  double sun_azimuth = 0.0;                                                // rad
  double cloudiness = 0, precipitation = 0, wetness = 0, fog_density = 0;  // [0, 1]
};

struct WorldState {
  std::int64_t tick = 0;  // ticks since reset
  double dt = 0.1;        // s per tick
  double time() const { return static_cast<double>(tick) * dt; }

  EgoState ego;
  std::vector<Actor> actors;  // background vehicles and pedestrians near the ego
  // Actors beyond the sensing radius (TrafficConfig::sense_radius) but close enough to touch
  // the ego: seen only by the monitors (collisions), never by the observation or the agents.
  std::vector<Actor> contact_actors;
  std::vector<SignalState> stop_lines;        // per RoadMap::stop_lines; None for stop signs
  std::vector<BackgroundVehicle> background;  // every background vehicle on the road (TrafficSim::Read)
  Weather weather;
};

}  // namespace sd
