// Traffic-light poles and heads of the static scene: one pole per signalised approach, with a
// mast arm and one head over each lane plus a low head on the pole, placed at the stop line
// (near side, European) or across the junction (far side, US). Each head's lamps carry the
// stop-line index so the shader lights them from the live signal states.
#pragma once

#include <vector>

#include "core/road_map.hpp"
#include "render/camera/camera_config.hpp"
#include "render/camera/scene_chunk_index.hpp"
#include "render/camera/scene_tiles.hpp"
#include "render/camera/static_scene.hpp"

namespace sd {

// From the stop lines in `sel`; an approach whose pole stands outside the kept tiles is skipped.
void AddSignalHeads(const RoadMap& map, const SceneSelection& sel, const CameraConfig& config, SceneTiles& tiles,
                    std::vector<SignalHead>& heads);

}  // namespace sd
