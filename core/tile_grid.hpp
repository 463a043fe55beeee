// TileGrid: the one spatial index of the project. A world-aligned square grid (cells of `cell`
// metres aligned to multiples of `cell`) over the map bounds with, per cell, the sorted list of
// item indices (lane segments, markings, stop lines, junctions) whose bounding box touches it,
// stored compactly (CSR) for the occupied cells only: memory follows the drivable area, not
// the bounding box (a net with one node 1,000 km away costs no more than the roads). Built
// once per map; lets per-tick queries and tile rasterisation cost what is near the ego.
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
  std::int64_t CellId(int i, int j) const { return static_cast<std::int64_t>(j) * nx_ + i; }
  // Inclusive cell index ranges overlapping an axis-aligned box, clamped to the grid (empty
  // when i0 > i1).
  void CellRange(const Bounds& b, int& i0, int& i1, int& j0, int& j1) const;

  // Building: add an item for every cell its box touches, then Finalize once.
  void Add(int item, const Bounds& b);
  void Finalize();

  // Items of one cell (sorted, unique; empty for a cell nothing touches). Valid after Finalize.
  std::pair<const int*, const int*> Items(std::int64_t cell_id) const;
  // Unique items of all cells overlapping `b`, appended to `out` (cleared first).
  void Query(const Bounds& b, std::vector<int>& out) const;
  std::size_t memory_bytes() const;
  std::size_t occupied_cells() const { return cells_.size(); }

 private:
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::pair<std::int64_t, int>> pending_;  // (cell, item) before Finalize
  std::vector<std::int64_t> cells_;                    // occupied cell ids, ascending
  std::vector<int> offsets_, items_;                   // items of cells_[k]: [offsets_[k], offsets_[k+1])
};

}  // namespace sd
