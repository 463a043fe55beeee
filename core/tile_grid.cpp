#include "core/tile_grid.hpp"

#include <algorithm>
#include <cmath>

namespace sd {

TileGrid::TileGrid(const Bounds& bounds, double cell) : cell_(cell) {
  x0_ = std::floor(bounds.min.x() / cell) * cell;
  y0_ = std::floor(bounds.min.y() / cell) * cell;
  nx_ = std::max(1, static_cast<int>(std::floor((bounds.max.x() - x0_) / cell)) + 1);
  ny_ = std::max(1, static_cast<int>(std::floor((bounds.max.y() - y0_) / cell)) + 1);
  offsets_.assign(1, 0);
}

void TileGrid::CellRange(const Bounds& b, int& i0, int& i1, int& j0, int& j1) const {
  i0 = std::max(0, static_cast<int>(std::floor((b.min.x() - x0_) / cell_)));
  j0 = std::max(0, static_cast<int>(std::floor((b.min.y() - y0_) / cell_)));
  i1 = std::min(nx_ - 1, static_cast<int>(std::floor((b.max.x() - x0_) / cell_)));
  j1 = std::min(ny_ - 1, static_cast<int>(std::floor((b.max.y() - y0_) / cell_)));
}

void TileGrid::Add(int item, const Bounds& b) {
  int i0, i1, j0, j1;
  CellRange(b, i0, i1, j0, j1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) pending_.emplace_back(CellId(i, j), item);
}

void TileGrid::Finalize() {
  std::sort(pending_.begin(), pending_.end());
  pending_.erase(std::unique(pending_.begin(), pending_.end()), pending_.end());
  cells_.clear();
  offsets_.assign(1, 0);
  items_.resize(pending_.size());
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    if (cells_.empty() || cells_.back() != pending_[k].first) {
      cells_.push_back(pending_[k].first);
      offsets_.push_back(offsets_.back());
    }
    items_[k] = pending_[k].second;
    ++offsets_.back();
  }
  pending_.clear();
  pending_.shrink_to_fit();
}

std::pair<const int*, const int*> TileGrid::Items(std::int64_t cell_id) const {
  const auto it = std::lower_bound(cells_.begin(), cells_.end(), cell_id);
  if (it == cells_.end() || *it != cell_id) return {items_.data(), items_.data()};
  const std::size_t k = static_cast<std::size_t>(it - cells_.begin());
  return {items_.data() + offsets_[k], items_.data() + offsets_[k + 1]};
}

void TileGrid::Query(const Bounds& b, std::vector<int>& out) const {
  out.clear();
  if (empty()) return;
  int i0, i1, j0, j1;
  CellRange(b, i0, i1, j0, j1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      auto [first, last] = Items(CellId(i, j));
      out.insert(out.end(), first, last);
    }
  if (i1 > i0 || j1 > j0) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
}

std::size_t TileGrid::memory_bytes() const {
  return cells_.capacity() * sizeof(std::int64_t) + (offsets_.capacity() + items_.capacity()) * sizeof(int);
}

}  // namespace sd
