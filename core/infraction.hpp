// Infractions and episode-ending events, as a list each tick returns (never callbacks).
#pragma once

#include <string>
#include <vector>

namespace sd {

enum class EventType {
  CollisionVehicle,     // ego box overlapped a vehicle
  CollisionPedestrian,  // ego box overlapped a pedestrian
  CollisionLayout,      // ego hit static layout (kept for the leaderboard table; unused by SUMO towns)
  RedLight,             // ego's rear crossed a red stop line
  StopSign,             // ego passed a stop line without coming below 0.1 m/s in its zone
  OutsideLanes,         // ego drove outside drivable lanes (distance in `value`)
  RouteDeviation,       // ego left the route by more than the limit
  Blocked,              // ego stood still for too long
  Timeout,              // episode ran past its time budget
  RouteCompleted,       // ego reached the goal
  NumericalError        // the dynamics produced a non-finite state
};

// Name used in files and summaries ("collision_vehicle", "red_light", ...).
const char* EventName(EventType type);

struct Event {
  EventType type;
  double t = 0;              // s since episode start
  double x = 0, y = 0;       // m, map frame, ego position
  int actor = -1;            // actor uid involved, -1 none
  double value = 0;          // event-specific (e.g. metres driven outside lanes)
  double ego_speed = 0;      // m/s, the ego's speed at the event
  bool on_crossing = false;  // the ego's footprint overlapped a pedestrian crossing
  std::string actor_id{};    // the actor's simulator id (Actor::id), "" none
  std::string actor_type{};  // and its type id (Actor::type), "" none
};

using EventList = std::vector<Event>;

}  // namespace sd
