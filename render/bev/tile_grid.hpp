// TileGrid: a world-aligned square grid over the map bounds with, per cell, the list of item
// indices (lanes, markings, stop lines) whose geometry touches it, stored compactly (CSR).
// Built once per map; lets per-tick queries and tile rasterisation cost what is near the ego,
// not what is in the whole network.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/geometry.hpp"

namespace sd {

class TileGrid {
 public:
  TileGrid() = default;
  // Cells of `cell` metres aligned to multiples of `cell`, covering `bounds`.
  TileGrid(const Bounds& bounds, double cell);

  double cell() const { return cell_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  bool empty() const { return nx_ == 0 || ny_ == 0; }
  // Map-frame lower-left corner of cell (i, j).
  Vec2 CellOrigin(int i, int j) const { return {x0_ + i * cell_, y0_ + j * cell_}; }
  int CellId(int i, int j) const { return j * nx_ + i; }
  // Inclusive cell index ranges overlapping an axis-aligned box (empty when i0 > i1).
  void CellRange(const Bounds& b, int& i0, int& i1, int& j0, int& j1) const;

  // Building: add an item for every cell its box touches, then Finalize once.
  void Add(int item, const Bounds& b);
  void Finalize();

  // Items of one cell (sorted, unique). Valid after Finalize.
  std::pair<const int*, const int*> Items(int cell_id) const {
    return {items_.data() + offsets_[cell_id], items_.data() + offsets_[cell_id + 1]};
  }
  // Unique items of all cells overlapping `b`, appended to `out` (cleared first).
  void Query(const Bounds& b, std::vector<int>& out) const;
  std::size_t memory_bytes() const;

 private:
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::pair<int, int>> pending_;  // (cell, item) before Finalize
  std::vector<int> offsets_, items_;
};

}  // namespace sd
