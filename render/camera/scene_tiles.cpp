#include "render/camera/scene_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace sd {

std::pair<int, int> SceneTiles::Cell(const Vec2& anchor) const {
  return {static_cast<int>(std::floor(anchor.x() / size_)), static_cast<int>(std::floor(anchor.y() / size_))};
}

void SceneTiles::KeepOnly(const Bounds& area) {
  clipped_ = true;
  const double half = 0.5 * size_;  // cell of the first and the last tile centre inside
  std::tie(i0_, j0_) = Cell(area.min + Vec2(half, half));
  std::tie(i1_, j1_) = Cell(area.max - Vec2(half, half));
}

bool SceneTiles::Keeps(const Vec2& anchor) const {
  if (!clipped_) return true;
  const auto [i, j] = Cell(anchor);
  return i >= i0_ && i <= i1_ && j >= j0_ && j <= j1_;
}

MeshBuilder& SceneTiles::For(const Vec2& anchor, SceneLayer layer) {
  if (!Keeps(anchor)) {
    discard_.vertices().clear();
    return discard_;
  }
  return tiles_[Cell(anchor)][static_cast<int>(layer)];
}

void SceneTiles::Finish(std::vector<Vertex>& vertices, std::vector<SceneTile>& tiles) const {
  vertices.clear();
  tiles.clear();
  for (const auto& [key, layers] : tiles_) {
    if (layers[0].vertices().empty() && layers[1].vertices().empty()) continue;
    SceneTile t;
    t.first = static_cast<int>(vertices.size());
    t.base_count = static_cast<int>(layers[0].vertices().size());
    t.detail_count = static_cast<int>(layers[1].vertices().size());
    bool any = false;
    t.z_max = -1e9f;
    for (const MeshBuilder& mesh : layers)
      for (const Vertex& v : mesh.vertices()) {
        const Vec2 p(v.p[0] + origin_.x(), v.p[1] + origin_.y());
        if (!any) {
          t.bounds.min = t.bounds.max = p;
          any = true;
        }
        t.bounds.Extend(p);
        t.z_max = std::max(t.z_max, v.p[2]);
      }
    for (const MeshBuilder& mesh : layers)
      vertices.insert(vertices.end(), mesh.vertices().begin(), mesh.vertices().end());
    tiles.push_back(t);
  }
}

std::vector<Polyline> SplitPolyline(const Polyline& line, double max_length) {
  std::vector<Polyline> out;
  if (line.size() < 2) return out;
  Polyline cur{line.front()};
  double len = 0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    Vec2 a = cur.back();
    const Vec2 b = line[i];
    double seg = (b - a).norm();
    while (len + seg > max_length && seg > 1e-9) {
      const double t = (max_length - len) / seg;
      const Vec2 m = a + t * (b - a);
      cur.push_back(m);
      out.push_back(cur);
      cur = {m};
      a = m;
      seg = (b - a).norm();
      len = 0;
    }
    cur.push_back(b);
    len += seg;
  }
  if (cur.size() >= 2) out.push_back(cur);
  return out;
}

}  // namespace sd
