// StaticScene: the town's immutable 3-D geometry, built once per RoadMap (MuJoCo's model side):
// terrain, road surfaces (lanes and junctions), lane markings as in the BEV lane channel,
// stop lines, raised sidewalks with kerbs, zebra crossings, seeded buildings, trees, lamps and
// furniture, and traffic-light poles with heads whose lamps read their stop line's live state.
// Vertices are float metres relative to `origin` (map frame, z up), binned into tiles.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/road_map.hpp"
#include "render/camera/camera_config.hpp"
#include "render/camera/scene_chunk_index.hpp"
#include "render/camera/scene_tiles.hpp"

namespace sd {

// A traffic-light head: three lamps facing the traffic of one stop line (map frame, m).
struct SignalHead {
  int stop_line = -1;                  // index into RoadMap::stop_lines (and WorldState::stop_lines)
  Eigen::Vector3d red, yellow, green;  // lamp centres
  double facing = 0;                   // rad, direction the lamps face (against the traffic)
};

struct StaticScene {
  Vec2 origin{0, 0};  // map frame; vertex positions are relative to it
  double tile_size = 32;
  std::vector<Vertex> vertices;  // tile by tile
  std::vector<SceneTile> tiles;
  std::vector<SignalHead> heads;
  std::vector<Eigen::Vector3d> street_lights;  // lamp bulbs, map frame (m)
  std::size_t triangles() const { return vertices.size() / 3; }
};

constexpr double kSceneTileSize = 32.0;  // m

// The scene's origin for `map`: the centre of its bounds, rounded to whole metres.
Vec2 SceneOrigin(const RoadMap& map);

// The whole town.
StaticScene BuildStaticScene(const RoadMap& map, const CameraConfig& config);

// The tiles inside `area` (map frame, m, tile-aligned: a scene chunk), from the elements `sel`
// (those near the area, SceneChunkIndex). Scenery avoids what lies within `occupancy_margin` m
// of the area; each tile is what the whole-town build puts there except where scenery would
// have been displaced by a building placed from outside that margin.
StaticScene BuildStaticScene(const RoadMap& map, const CameraConfig& config, const Bounds& area,
                             const SceneSelection& sel, double occupancy_margin);

// Heights used by the builders (m).
constexpr float kKerbHeight = 0.15f;
constexpr float kMarkingZ = 0.015f;

}  // namespace sd
