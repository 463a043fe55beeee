// Whether a box (the ego's footprint) stands on a pedestrian crossing: each segment of a
// crossing's centreline, widened to the crossing's width, is an oriented box, tested with
// the separating-axis overlap. A linear scan over the crossings with a bounds check first:
// meant for events and per-route precomputation, not per actor and tick.
#pragma once

#include "core/geometry.hpp"
#include "core/road_map.hpp"

namespace sd {

// Index into map.crossings of a crossing the box overlaps, -1 none.
int OverlappedCrossing(const RoadMap& map, const OrientedBox& box);

}  // namespace sd
