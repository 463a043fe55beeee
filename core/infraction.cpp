// Event names as written in files and summaries (snake_case).
#include "core/infraction.hpp"

namespace sd {

const char* EventName(EventType type) {
  switch (type) {
    case EventType::CollisionVehicle:
      return "collision_vehicle";
    case EventType::CollisionPedestrian:
      return "collision_pedestrian";
    case EventType::CollisionLayout:
      return "collision_layout";
    case EventType::RedLight:
      return "red_light";
    case EventType::StopSign:
      return "stop_sign";
    case EventType::OutsideLanes:
      return "outside_lanes";
    case EventType::RouteDeviation:
      return "route_deviation";
    case EventType::Blocked:
      return "blocked";
    case EventType::Timeout:
      return "timeout";
    case EventType::RouteCompleted:
      return "route_completed";
    case EventType::NumericalError:
      return "numerical_error";
  }
  return "unknown";
}

}  // namespace sd
