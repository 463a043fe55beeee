// SceneChunkIndex: which map elements can put geometry into each square chunk of the camera
// scene (map frame, `chunk_size` m, aligned to the scene tiles), so a chunk is built from the
// elements near it instead of the whole town. An element is listed in every chunk that its
// bounding box, grown by `margin` m, overlaps: the margin covers what a builder places away
// from its element (far-side signal poles up to ~62 m past the stop line, buildings ~25 m
// behind the kerb). Built once per map; its memory follows the elements, not the net's extent.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/road_map.hpp"

namespace sd {

// Indices into the RoadMap's vectors, ascending, that a scene build visits.
struct SceneSelection {
  std::vector<int> lanes, edges, junctions, markings, stop_lines, crossings;
  std::size_t size() const {
    return lanes.size() + edges.size() + junctions.size() + markings.size() + stop_lines.size() + crossings.size();
  }
};

// Every element of `map` (the whole-town build).
SceneSelection SelectAll(const RoadMap& map);

// Integer chunk coordinates (floor(x / chunk_size), floor(y / chunk_size)).
struct ChunkKey {
  int i = 0, j = 0;
  bool operator==(const ChunkKey& o) const { return i == o.i && j == o.j; }
  std::int64_t Packed() const { return (static_cast<std::int64_t>(i) << 32) ^ static_cast<std::uint32_t>(j); }
};

class SceneChunkIndex {
 public:
  SceneChunkIndex(const RoadMap& map, double chunk_size, double margin);

  double chunk_size() const { return size_; }
  double margin() const { return margin_; }
  ChunkKey KeyOf(const Vec2& p) const;
  Bounds AreaOf(const ChunkKey& k) const;  // m, map frame
  // The elements for chunk k (empty where no element comes near).
  const SceneSelection& At(const ChunkKey& k) const;
  std::size_t num_chunks() const { return chunks_.size(); }

 private:
  template <typename F>
  void Add(const Bounds& b, F&& list_of);

  double size_, margin_;
  std::unordered_map<std::int64_t, SceneSelection> chunks_;
  SceneSelection empty_;
};

}  // namespace sd
