// The ego's SUMO vehicle type: an additional file declaring kEgoBaseType with teleporting off
// (timeToTeleport and timeToTeleportBidi -1, which SUMO 1.15 honours per type). SUMO's own
// `--time-to-teleport` (120 s, sumo_args.cpp) still moves stuck background vehicles, but never
// the ego: a standing ego stays where we put it until the episode's blocked limit (180 s,
// core/episode_monitor.hpp) ends the episode. Each reset copies this type into the ego's own
// and sets its length, width and minGap (m).
#pragma once

#include <string>

namespace sd {

inline constexpr const char* kEgoBaseType = "sd_ego_base";

// Writes the file (once per `tag`, unique per simulation within one process) into the
// process's temporary folder and returns its path; RuntimeFailure when it cannot be written.
std::string WriteEgoVehicleType(const std::string& tag);

}  // namespace sd
