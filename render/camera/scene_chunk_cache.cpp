#include "render/camera/scene_chunk_cache.hpp"

#include <algorithm>
#include <cmath>

namespace sd {
namespace {

double SquaredDistanceTo(const Bounds& b, const Vec2& p) {
  const Vec2 q(std::clamp(p.x(), b.min.x(), b.max.x()), std::clamp(p.y(), b.min.y(), b.max.y()));
  return (q - p).squaredNorm();
}

}  // namespace

SceneChunkCache::SceneChunkCache(const RoadMap& map, const CameraConfig& config, double range)
    : map_(map),
      config_(config),
      range_(range),
      index_(map, kChunkSize, kMargin),
      origin_(SceneOrigin(map)),
      // A disc of radius r touches at most (ceil(2r / size) + 1)^2 chunks; one more ring of
      // slack keeps the chunks just left behind while the ego turns.
      capacity_(static_cast<std::size_t>(std::pow(std::ceil(2 * range / kChunkSize) + 2, 2))) {}

const std::vector<const SceneChunk*>& SceneChunkCache::Update(const Vec2& p) {
  ++tick_;
  in_range_.clear();
  built_.clear();
  evicted_.clear();
  const ChunkKey lo = index_.KeyOf(p - Vec2(range_, range_)), hi = index_.KeyOf(p + Vec2(range_, range_));
  std::vector<std::pair<double, const SceneChunk*>> near;
  for (int j = lo.j; j <= hi.j; ++j)
    for (int i = lo.i; i <= hi.i; ++i) {
      const ChunkKey key{i, j};
      const Bounds area = index_.AreaOf(key);
      const double d2 = SquaredDistanceTo(area, p);
      if (d2 > range_ * range_) continue;
      std::unique_ptr<SceneChunk>& slot = chunks_[key.Packed()];
      if (!slot) {
        slot = std::make_unique<SceneChunk>();
        slot->id = next_id_++;
        slot->key = key;
        slot->area = area;
        slot->scene = BuildStaticScene(map_, config_, area, index_.At(key), kMargin);
        built_.push_back(slot.get());
      }
      slot->last_used = tick_;
      near.emplace_back(d2, slot.get());
    }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second->id < b.second->id);
  });
  for (const auto& [d2, chunk] : near) in_range_.push_back(chunk);
  Evict();
  return in_range_;
}

void SceneChunkCache::Evict() {
  while (chunks_.size() > capacity_) {
    auto oldest = chunks_.end();
    for (auto it = chunks_.begin(); it != chunks_.end(); ++it)
      if (oldest == chunks_.end() || it->second->last_used < oldest->second->last_used ||
          (it->second->last_used == oldest->second->last_used && it->second->id < oldest->second->id))
        oldest = it;
    if (oldest->second->last_used == tick_) break;  // everything left is in range
    evicted_.push_back(oldest->second->id);
    chunks_.erase(oldest);
  }
}

std::size_t SceneChunkCache::resident_triangles() const {
  std::size_t n = 0;
  for (const auto& [key, chunk] : chunks_) n += chunk->scene.triangles();
  return n;
}

}  // namespace sd
