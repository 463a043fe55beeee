#include "render/camera/scene_chunk_index.hpp"

#include <cmath>
#include <numeric>

namespace sd {
namespace {

std::vector<int> Iota(std::size_t n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

Bounds AroundPoint(const Vec2& p) { return Bounds{p, p}; }

}  // namespace

SceneSelection SelectAll(const RoadMap& map) {
  SceneSelection s;
  s.lanes = Iota(map.lanes.size());
  s.edges = Iota(map.edges.size());
  s.junctions = Iota(map.junctions.size());
  s.markings = Iota(map.markings.size());
  s.stop_lines = Iota(map.stop_lines.size());
  s.crossings = Iota(map.crossings.size());
  return s;
}

SceneChunkIndex::SceneChunkIndex(const RoadMap& map, double chunk_size, double margin)
    : size_(chunk_size), margin_(margin) {
  // Elements are visited in index order, so every list comes out ascending.
  for (int k = 0; k < static_cast<int>(map.lanes.size()); ++k)
    if (!map.lanes[k].shape.empty())
      Add(Bounds::Of(map.lanes[k].shape), [k](SceneSelection& s) { s.lanes.push_back(k); });
  for (int k = 0; k < static_cast<int>(map.edges.size()); ++k) {
    const Edge& e = map.edges[k];
    if (e.lanes.empty() || map.lanes[e.lanes.front()].shape.empty()) continue;
    Add(Bounds::Of(map.lanes[e.lanes.front()].shape), [k](SceneSelection& s) { s.edges.push_back(k); });
  }
  for (int k = 0; k < static_cast<int>(map.junctions.size()); ++k) {
    const Junction& j = map.junctions[k];
    Add(j.polygon.empty() ? AroundPoint(j.center) : Bounds::Of(j.polygon),
        [k](SceneSelection& s) { s.junctions.push_back(k); });
  }
  for (int k = 0; k < static_cast<int>(map.markings.size()); ++k)
    if (!map.markings[k].line.empty())
      Add(Bounds::Of(map.markings[k].line), [k](SceneSelection& s) { s.markings.push_back(k); });
  for (int k = 0; k < static_cast<int>(map.stop_lines.size()); ++k)
    Add(AroundPoint(map.stop_lines[k].center()), [k](SceneSelection& s) { s.stop_lines.push_back(k); });
  for (int k = 0; k < static_cast<int>(map.crossings.size()); ++k)
    if (!map.crossings[k].shape.empty())
      Add(Bounds::Of(map.crossings[k].shape), [k](SceneSelection& s) { s.crossings.push_back(k); });
}

template <typename F>
void SceneChunkIndex::Add(const Bounds& b, F&& list_of) {
  const ChunkKey lo = KeyOf(b.min - Vec2(margin_, margin_)), hi = KeyOf(b.max + Vec2(margin_, margin_));
  for (int j = lo.j; j <= hi.j; ++j)
    for (int i = lo.i; i <= hi.i; ++i) list_of(chunks_[ChunkKey{i, j}.Packed()]);
}

ChunkKey SceneChunkIndex::KeyOf(const Vec2& p) const {
  return {static_cast<int>(std::floor(p.x() / size_)), static_cast<int>(std::floor(p.y() / size_))};
}

Bounds SceneChunkIndex::AreaOf(const ChunkKey& k) const {
  return Bounds{Vec2(k.i * size_, k.j * size_), Vec2((k.i + 1) * size_, (k.j + 1) * size_)};
}

const SceneSelection& SceneChunkIndex::At(const ChunkKey& k) const {
  const auto it = chunks_.find(k.Packed());
  return it == chunks_.end() ? empty_ : it->second;
}

}  // namespace sd
