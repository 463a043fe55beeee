// SceneChunkCache: the camera scene built lazily, in square chunks of kChunkSize m around the
// ego, instead of once for the whole town: the chunks within the draw distance are built when
// first needed (from the map elements near them, SceneChunkIndex) and kept in a cache of
// bounded size (least recently used out), so the scene's memory and the per-frame tile loop
// follow the draw distance, not the size of the net. GL-free: the renderer uploads what Update
// built and frees what it evicted, by chunk id.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/road_map.hpp"
#include "render/camera/camera_config.hpp"
#include "render/camera/scene_chunk_index.hpp"
#include "render/camera/static_scene.hpp"

namespace sd {

struct SceneChunk {
  std::uint64_t id = 0;  // unique per build (a rebuilt chunk gets a new id)
  ChunkKey key;
  Bounds area;  // map frame, m
  StaticScene scene;
  std::uint64_t last_used = 0;  // Update count when last in range
};

class SceneChunkCache {
 public:
  static constexpr double kChunkSize = 128.0;  // m, four 32 m tiles
  static constexpr double kMargin = 64.0;      // m, SceneChunkIndex margin and occupancy margin

  // `range`: m around the ego that must be resident (the draw distance plus the camera's
  // offset from the ego).
  SceneChunkCache(const RoadMap& map, const CameraConfig& config, double range);

  // Makes every chunk within `range` of p resident, building the missing ones, and evicts the
  // least recently used chunks beyond capacity(). Returns the resident chunks within range of
  // p, nearest first.
  const std::vector<const SceneChunk*>& Update(const Vec2& p);

  // Ids of the chunks built (resp. evicted) by the last Update.
  const std::vector<const SceneChunk*>& built() const { return built_; }
  const std::vector<std::uint64_t>& evicted() const { return evicted_; }

  const Vec2& origin() const { return origin_; }
  std::size_t capacity() const { return capacity_; }
  std::size_t num_resident() const { return chunks_.size(); }
  std::size_t resident_triangles() const;
  std::uint64_t chunks_built() const { return next_id_; }
  const SceneChunkIndex& index() const { return index_; }

 private:
  void Evict();

  const RoadMap& map_;
  CameraConfig config_;
  double range_;
  SceneChunkIndex index_;
  Vec2 origin_;
  std::size_t capacity_;
  std::unordered_map<std::int64_t, std::unique_ptr<SceneChunk>> chunks_;
  std::vector<const SceneChunk*> in_range_, built_;
  std::vector<std::uint64_t> evicted_;
  std::uint64_t tick_ = 0, next_id_ = 0;
};

}  // namespace sd
