// TileGrid: the cells' placement (aligned to multiples of the cell size), CellRange at and past
// the bounds, per-cell item lists sorted and unique, and Query returning exactly the items of
// the cells a box overlaps, once each.
#include "core/tile_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

namespace sd {
namespace {

Bounds Box(double x0, double y0, double x1, double y1) { return Bounds{Vec2(x0, y0), Vec2(x1, y1)}; }

struct Range {
  int i0, i1, j0, j1;
  bool empty() const { return i0 > i1 || j0 > j1; }
};

Range RangeOf(const TileGrid& g, const Bounds& b) {
  Range r{};
  g.CellRange(b, r.i0, r.i1, r.j0, r.j1);
  return r;
}

std::vector<int> ItemsOf(const TileGrid& g, int i, int j) {
  const auto [first, last] = g.Items(g.CellId(i, j));
  return std::vector<int>(first, last);
}

// Bounds (-3, 5)-(17, 24) in 10 m cells: x from -10, y from 0, 3 x 3 cells.
TileGrid SmallGrid() { return TileGrid(Box(-3, 5, 17, 24), 10.0); }

TEST(TileGrid, CellsAreAlignedToMultiplesOfTheCellSize) {
  const TileGrid g = SmallGrid();
  EXPECT_EQ(g.cell(), 10.0);
  EXPECT_EQ(g.nx(), 3);
  EXPECT_EQ(g.ny(), 3);
  EXPECT_FALSE(g.empty());
  EXPECT_EQ(g.CellOrigin(0, 0), Vec2(-10, 0));
  EXPECT_EQ(g.CellOrigin(2, 1), Vec2(10, 10));
  EXPECT_EQ(g.CellId(2, 1), 5);
  EXPECT_EQ(g.CellId(0, 2), 6);
  // A max on a cell boundary gets the cell that starts there.
  const TileGrid exact(Box(0, 0, 20, 10), 10.0);
  EXPECT_EQ(exact.nx(), 3);
  EXPECT_EQ(exact.ny(), 2);
  EXPECT_TRUE(TileGrid().empty());
}

TEST(TileGrid, CellRangeInsideOnBoundariesAndClampedToTheGrid) {
  const TileGrid g = SmallGrid();
  Range r = RangeOf(g, Box(1, 11, 2, 12));
  EXPECT_EQ(r.i0, 1);
  EXPECT_EQ(r.i1, 1);
  EXPECT_EQ(r.j0, 1);
  EXPECT_EQ(r.j1, 1);
  // x = 0 is where cell 1 starts: a box ending there touches it, one starting there is in it.
  r = RangeOf(g, Box(-5, 1, 0, 2));
  EXPECT_EQ(r.i0, 0);
  EXPECT_EQ(r.i1, 1);
  r = RangeOf(g, Box(0, 1, 3, 2));
  EXPECT_EQ(r.i0, 1);
  EXPECT_EQ(r.i1, 1);
  // Past the bounds: clamped to the grid's cells.
  r = RangeOf(g, Box(-100, -100, 100, 100));
  EXPECT_EQ(r.i0, 0);
  EXPECT_EQ(r.i1, 2);
  EXPECT_EQ(r.j0, 0);
  EXPECT_EQ(r.j1, 2);
  r = RangeOf(g, Box(-10.5, 25, -9.5, 35));  // over the top-left cell's outer edges
  EXPECT_EQ(r.i0, 0);
  EXPECT_EQ(r.i1, 0);
  EXPECT_EQ(r.j0, 2);
  EXPECT_EQ(r.j1, 2);
  // Wholly outside: an empty range on that axis.
  EXPECT_TRUE(RangeOf(g, Box(-50, 5, -20, 6)).empty());
  EXPECT_TRUE(RangeOf(g, Box(30, 5, 40, 6)).empty());
  EXPECT_TRUE(RangeOf(g, Box(0, -30, 5, -1)).empty());
  EXPECT_TRUE(RangeOf(g, Box(0, 30, 5, 31)).empty());
}

TEST(TileGrid, EachCellListsItsItemsSortedAndOnce) {
  TileGrid g = SmallGrid();
  g.Add(5, Box(1, 11, 2, 12));
  g.Add(2, Box(3, 13, 4, 14));
  g.Add(5, Box(5, 15, 6, 16));    // the same item again in the same cell
  g.Add(7, Box(-5, 1, 5, 2));     // two cells: (0, 0) and (1, 0)
  g.Add(9, Box(-50, 5, -20, 6));  // outside: no cell
  g.Finalize();
  EXPECT_EQ(ItemsOf(g, 1, 1), (std::vector<int>{2, 5}));
  EXPECT_EQ(ItemsOf(g, 0, 0), (std::vector<int>{7}));
  EXPECT_EQ(ItemsOf(g, 1, 0), (std::vector<int>{7}));
  int total = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) total += static_cast<int>(ItemsOf(g, i, j).size());
  EXPECT_EQ(total, 4);
  EXPECT_GE(g.memory_bytes(), (9 + 1 + 4) * sizeof(int));
}

TEST(TileGrid, QueryReturnsEachItemOfTheOverlappedCellsOnce) {
  TileGrid g = SmallGrid();
  g.Add(3, Box(-8, 2, 14, 22));   // all nine cells
  g.Add(1, Box(12, 21, 13, 22));  // cell (2, 2) only
  g.Add(4, Box(-9, 1, -8, 2));    // cell (0, 0) only
  g.Finalize();
  std::vector<int> out = {99, 98};  // cleared first
  g.Query(Box(-20, -20, 40, 40), out);
  EXPECT_EQ(out, (std::vector<int>{1, 3, 4}));
  g.Query(Box(11, 11, 12, 12), out);  // cell (2, 1): item 3 only
  EXPECT_EQ(out, (std::vector<int>{3}));
  g.Query(Box(-5, 5, 15, 6), out);  // row 0: items 3 and 4
  EXPECT_EQ(out, (std::vector<int>{3, 4}));
  g.Query(Box(50, 50, 60, 60), out);  // outside the grid
  EXPECT_TRUE(out.empty());
  out = {1};
  TileGrid().Query(Box(0, 0, 1, 1), out);
  EXPECT_TRUE(out.empty());
}

TEST(TileGrid, QueryMatchesABruteForceOverRandomBoxes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-10, 110), size(0, 25);
  auto random_box = [&] {
    const double x = pos(rng), y = pos(rng);
    return Box(x, y, x + size(rng), y + size(rng));
  };
  TileGrid g(Box(0, 0, 100, 80), 7.0);
  std::vector<Range> item_cells;
  for (int k = 0; k < 300; ++k) {
    const Bounds b = random_box();
    g.Add(k, b);
    item_cells.push_back(RangeOf(g, b));
  }
  g.Finalize();
  std::vector<int> out;
  for (int q = 0; q < 200; ++q) {
    const Bounds b = random_box();
    const Range r = RangeOf(g, b);
    std::vector<int> want;  // items sharing a cell with the query box
    for (int k = 0; k < 300; ++k) {
      const Range& c = item_cells[k];
      if (!r.empty() && !c.empty() && c.i0 <= r.i1 && r.i0 <= c.i1 && c.j0 <= r.j1 && r.j0 <= c.j1) want.push_back(k);
    }
    g.Query(b, out);
    ASSERT_EQ(out, want) << "query " << q;
  }
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// Memory follows what is indexed, not the bounds: two small items 1,000 km apart.
TEST(TileGrid, StoresOccupiedCellsOnly) {
  TileGrid g(Bounds{{0, 0}, {1.0e6, 1.0e6}}, 10.0);  // 10^10 cells
  g.Add(0, Bounds{{1, 1}, {2, 2}});
  g.Add(1, Bounds{{999995, 999995}, {999996, 999996}});
  g.Finalize();
  EXPECT_EQ(g.occupied_cells(), 2u);
  EXPECT_LT(g.memory_bytes(), 1024u);
  std::vector<int> out;
  g.Query(Bounds{{999990, 999990}, {1.0e6, 1.0e6}}, out);
  EXPECT_EQ(out, std::vector<int>{1});
  auto [first, last] = g.Items(g.CellId(50000, 50000));  // an empty cell in the middle
  EXPECT_EQ(first, last);
}

}  // namespace
}  // namespace sd
