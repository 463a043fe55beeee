// Unit meshes of the dynamic actors, drawn instanced (one instance per actor and camera).
// Vehicle: body (instance colour), glass cabin, roof, head and brake lights and, above low
// detail, wheels; in unit box coordinates (x, y in [-0.5, 0.5], z in [0, 1]) that the vertex
// shader scales by the instance's length, width and height. Pedestrian: a figure in metres
// facing +x (legs, torso in the instance colour, arms, head); Vertex::aux holds the limb id
// (1 left leg, 2 right leg, 3 left arm, 4 right arm) the shader swings with the walk phase.
#pragma once

#include <vector>

#include "render/camera/camera_config.hpp"
#include "render/camera/mesh_builder.hpp"

namespace sd {

std::vector<Vertex> VehicleMesh(DetailLevel detail);
std::vector<Vertex> PedestrianMesh(DetailLevel detail);

}  // namespace sd
