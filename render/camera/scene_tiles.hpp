// SceneTiles: static geometry binned into world-aligned square tiles (so a camera draws only
// the tiles in its view wedge and draw distance). Build with For(anchor) per primitive, then
// Finish() concatenates the tiles into one vertex array with each tile's range and bounds.
// KeepOnly(area) restricts the build to the tiles inside a tile-aligned area (a scene chunk):
// primitives anchored elsewhere go to a builder that is thrown away.
#pragma once

#include <array>
#include <map>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "render/camera/mesh_builder.hpp"

namespace sd {

// Geometry layers of a tile: the base (terrain, roads, sidewalks, buildings) is drawn up to the
// draw distance, the detail (markings, poles, lamps, trees, signal heads, furniture) only up to
// the detail distance: small things far away cost triangles and cover no pixels.
enum class SceneLayer : int { kBase = 0, kDetail = 1 };

struct SceneTile {
  Bounds bounds;         // map frame, of the tile's vertices (m)
  float z_max = 0;       // m, highest vertex
  int first = 0;         // first vertex in StaticScene::vertices; the base layer, then the detail layer
  int base_count = 0;    // vertices of the base layer
  int detail_count = 0;  // vertices of the detail layer (after the base)
};

class SceneTiles {
 public:
  SceneTiles(const Vec2& origin, double tile_size) : origin_(origin), size_(tile_size) {}
  // The builder of the tile holding `anchor` (map frame) for a layer; vertices are relative
  // to origin().
  MeshBuilder& For(const Vec2& anchor, SceneLayer layer = SceneLayer::kBase);
  // Keep only the tiles whose cells lie in `area` (map frame, m, aligned to tile_size).
  void KeepOnly(const Bounds& area);
  // Whether a primitive anchored at `anchor` lands in a kept tile.
  bool Keeps(const Vec2& anchor) const;
  const Vec2& origin() const { return origin_; }
  double tile_size() const { return size_; }
  // Concatenated vertices (tile by tile) and the tiles.
  void Finish(std::vector<Vertex>& vertices, std::vector<SceneTile>& tiles) const;

 private:
  std::pair<int, int> Cell(const Vec2& anchor) const;

  Vec2 origin_;
  double size_;
  bool clipped_ = false;
  int i0_ = 0, i1_ = -1, j0_ = 0, j1_ = -1;  // kept cells, inclusive, when clipped_
  MeshBuilder discard_;
  std::map<std::pair<int, int>, std::array<MeshBuilder, 2>> tiles_;  // ordered: deterministic layout
};

// Splits a polyline into consecutive pieces of at most `max_length` metres (sharing ends).
std::vector<Polyline> SplitPolyline(const Polyline& line, double max_length);

}  // namespace sd
