// Procedural scenery beside the roads, from a seed: buildings set back behind the sidewalks,
// trees, street lamps (whose bulbs light the night) and, at high detail, furniture (benches,
// bins, hydrants). Nothing is placed on roads, sidewalks, crossings or junctions (checked on a
// 1 m occupancy grid). Deterministic in (map, config.scenery_seed, config.detail).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/road_map.hpp"
#include "render/camera/camera_config.hpp"
#include "render/camera/scene_tiles.hpp"

namespace sd {

void AddScenery(const RoadMap& map, const CameraConfig& config, SceneTiles& tiles,
                std::vector<Eigen::Vector3d>& street_lights);

}  // namespace sd
