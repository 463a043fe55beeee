// StaticTileCache: the road and lane-marking BEV planes, rasterised once per world-aligned
// square tile (BevSpec::tile_size metres at BevSpec::pixels_per_meter) and kept in a small LRU
// cache. The ego view is composed by nearest-neighbour affine sampling of the few tiles under
// the BEV footprint (an own loop: cv::warpAffine cost 73 us per plane here). A per-tile
// index (TileGrid) of lanes and markings, built once, keeps the per-tick cost and memory
// independent of the network size (no raster of the whole map is ever allocated).
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/road_map.hpp"
#include "core/tile_grid.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {

class StaticTileCache {
 public:
  StaticTileCache(const RoadMap& map, const BevSpec& spec);

  // Writes the road and lane-marking planes (height x width, uint8, row-major) of the view
  // around `ego`. Either pointer may be null to skip that plane.
  void Render(const Pose2& ego, std::uint8_t* road, std::uint8_t* lane);

  // Drops all cached tiles (the next Render rasterises afresh).
  void Clear();
  int num_cached() const { return static_cast<int>(tiles_.size()); }
  int capacity() const { return capacity_; }
  long long tiles_rasterised() const { return rasterised_; }
  const TileGrid& lane_grid() const { return lanes_; }
  // Side of a tile raster in pixels, including the overlap margin on each side.
  int tile_pixels() const { return tile_px_ + 2 * kMargin; }

  // Rasterises tile (i, j) into two CV_8UC1 images (exposed for tests).
  void RasteriseTile(int i, int j, cv::Mat& road, cv::Mat& lane) const;

 private:
  struct Tile {
    std::int64_t id = -1;
    long long last_used = 0;
    cv::Mat both;  // tile_pixels() square, CV_8UC2: (road, lane) interleaved
  };
  static constexpr int kMargin = 2;  // px of overlap so seams never leave gaps
  static constexpr int kShift = 3;   // fractional bits for OpenCV drawing

  const Tile& GetTile(int i, int j);
  // Copies the tile's pixels into the BEV rectangle [x0, x1) x [y0, y1); M maps tile pixels
  // to BEV pixels.
  void SampleTile(const Tile& t, const double M[2][3], int x0, int y0, int x1, int y1, std::uint8_t* road,
                  std::uint8_t* lane) const;

  const RoadMap& map_;
  BevSpec spec_;
  int tile_px_ = 0;    // pixels per tile side, without margin
  double tile_m_ = 0;  // metres per tile side (tile_px_ / ppm)
  int capacity_ = 16;
  TileGrid lanes_;     // drivable lanes per tile
  TileGrid markings_;  // markings per tile (same cells as lanes_)
  std::vector<Tile> tiles_;
  cv::Mat scratch_road_, scratch_lane_;  // rasterisation scratch
  long long clock_ = 0, rasterised_ = 0;
};

}  // namespace sd
