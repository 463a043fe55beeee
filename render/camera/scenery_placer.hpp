// Procedural scenery beside the roads, from a seed: buildings set back behind the sidewalks,
// trees, street lamps (whose bulbs light the night) and, at high detail, furniture (benches,
// bins, hydrants). Nothing is placed on roads, sidewalks, crossings or junctions (checked on a
// 1 m occupancy grid over `area`, map frame). Each edge draws from its own generator (seeded by
// config.scenery_seed and the edge's index), so a chunk built from the edges near it places what
// the whole-town build places. Deterministic in (map, config.scenery_seed, config.detail).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/road_map.hpp"
#include "render/camera/camera_config.hpp"
#include "render/camera/scene_chunk_index.hpp"
#include "render/camera/scene_tiles.hpp"

namespace sd {

// Along the edges in `sel`, kept where `tiles` keeps them; street lamps' bulbs go to
// street_lights (map frame, m).
void AddScenery(const RoadMap& map, const SceneSelection& sel, const CameraConfig& config, const Bounds& area,
                SceneTiles& tiles, std::vector<Eigen::Vector3d>& street_lights);

}  // namespace sd
