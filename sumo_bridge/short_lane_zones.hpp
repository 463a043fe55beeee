// Where along a route the ego must not be moved by SUMO's moveToXY: around lanes shorter than
// kShortLaneLength (Bologna's 0.24 m edge 87[1][1], tiny junction lanes). A tick moves the ego
// further than such a lane is long, so moveToXY re-inserts it beyond the lane; SUMO 1.15 then
// keeps the ego as a partial occupant of the lane it jumped over after the ego's own list of
// lanes has dropped it, and a follower asking for the ego's back there aborts SUMO
// (MSVehicle::getBackPositionOnLane, "Request backPos of vehicle 'ego' for invalid lane").
// Inside a zone the backend lets SUMO drive the ego along its route by the distance ours
// moved (SUMO's own lane bookkeeping), and moveToXY resumes past the zone.
#pragma once

#include <vector>

#include "core/road_map.hpp"
#include "core/route.hpp"

namespace sd {

inline constexpr double kShortLaneLength = 2.5;  // m: lanes shorter than this can be jumped in one tick

// An interval of the route's arc length, m, measured at the ego's front bumper.
struct ArcInterval {
  double begin = 0, end = 0;
  bool Contains(double s) const { return s >= begin && s <= end; }
};

// The zones of `route` on `map` for an ego `ego_length` m long: from 2 m before each short lane
// (or gap between two waypoints that are not linked: a lane too short to hold a waypoint) to
// 1 m after the ego's back has left it. Sorted, may overlap.
std::vector<ArcInterval> ShortLaneZones(const RoadMap& map, const Route& route, double ego_length);

// True when `front_s` lies in one of `zones`.
bool InShortLaneZone(const std::vector<ArcInterval>& zones, double front_s);

}  // namespace sd
