// Where the background traffic is spawned: the edges near the ego's route. On a town-sized
// net that is every edge; on a city-sized one (the 15 x 11 km grid of scripts/make_large_net)
// a town's worth of traffic spread over the whole net would never meet the ego, and each
// spawn's trip would be routed across the whole city. CARLA's traffic manager keeps its
// traffic near the hero in the same spirit (hybrid physics radius, dormant-vehicle respawn).
#pragma once

#include <vector>

#include "core/road_map.hpp"
#include "core/route.hpp"

namespace sd {

// The edges of `pool` (indices into map.edges, their order kept) whose first lane passes within
// `radius` metres (map frame) of the route, sampled every 10 waypoints (about 10 m) and at its
// end. The whole pool when radius <= 0, the route has no waypoints, or fewer than two edges of
// the pool are that near (a spawn needs two). Keeping the order keeps every draw of a seeded
// generator over the pool unchanged where the radius covers the whole net.
std::vector<int> EdgesNearRoute(const RoadMap& map, const std::vector<int>& pool, const Route& route, double radius);

}  // namespace sd
