#include "render/bev/static_tile_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

namespace sd {
namespace {

Bounds SegmentBounds(const Vec2& a, const Vec2& b, double pad) {
  Bounds r;
  r.min = Vec2(std::min(a.x(), b.x()) - pad, std::min(a.y(), b.y()) - pad);
  r.max = Vec2(std::max(a.x(), b.x()) + pad, std::max(a.y(), b.y()) + pad);
  return r;
}

// Adds `item` to every cell touched by the polyline, padded by `pad` metres.
void AddPolyline(TileGrid& grid, int item, const Polyline& line, double pad) {
  if (line.empty()) return;
  if (line.size() == 1) {
    grid.Add(item, SegmentBounds(line[0], line[0], pad));
    return;
  }
  for (std::size_t k = 0; k + 1 < line.size(); ++k) grid.Add(item, SegmentBounds(line[k], line[k + 1], pad));
}

void ExtendBounds(Bounds& b, bool& any, const Polyline& line) {
  for (const Vec2& p : line) {
    if (!any) {
      b.min = b.max = p;
      any = true;
    } else {
      b.min = b.min.cwiseMin(p);
      b.max = b.max.cwiseMax(p);
    }
  }
}

}  // namespace

StaticTileCache::StaticTileCache(const RoadMap& map, const BevSpec& spec) : map_(map), spec_(spec) {
  const double ppm = spec.pixels_per_meter;
  tile_px_ = std::max(8, static_cast<int>(std::lround(spec.tile_size * ppm)));
  tile_m_ = tile_px_ / ppm;
  // Enough tiles for the worst-case (rotated) footprint, and at least the configured number.
  const double diag = std::hypot(spec.width, spec.height) / ppm;
  const int per_axis = static_cast<int>(std::ceil(diag / tile_m_)) + 1;
  capacity_ = std::max(spec.max_cached_tiles, per_axis * per_axis);

  Bounds b;
  bool any = false;
  for (const Lane& lane : map.lanes)
    if (lane.drivable) ExtendBounds(b, any, lane.shape);
  for (const LaneMarking& m : map.markings) ExtendBounds(b, any, m.line);
  if (!any) b.min = b.max = Vec2(0, 0);

  lanes_ = TileGrid(b, tile_m_);
  markings_ = TileGrid(b, tile_m_);
  const double margin_m = (kMargin + 1) / ppm;
  for (int k = 0; k < static_cast<int>(map.lanes.size()); ++k) {
    const Lane& lane = map.lanes[k];
    if (!lane.drivable) continue;
    // Mitred strip corners may stick out a little beyond half the width at sharp vertices.
    AddPolyline(lanes_, k, lane.shape, 0.75 * lane.width + margin_m);
  }
  const double mpad = spec.marking_width_px / ppm + margin_m;
  for (int k = 0; k < static_cast<int>(map.markings.size()); ++k) AddPolyline(markings_, k, map.markings[k].line, mpad);
  lanes_.Finalize();
  markings_.Finalize();
  tiles_.reserve(capacity_);
}

void StaticTileCache::Clear() { tiles_.clear(); }

void StaticTileCache::RasteriseTile(int i, int j, cv::Mat& road, cv::Mat& lane) const {
  const int n = tile_pixels();
  road.create(n, n, CV_8UC1);
  lane.create(n, n, CV_8UC1);
  road.setTo(0);
  lane.setTo(0);
  const Vec2 o = lanes_.CellOrigin(i, j);
  const double ppm = spec_.pixels_per_meter;
  const double top = o.y() + tile_m_;
  const double k = static_cast<double>(1 << kShift);
  auto to_px = [&](const Vec2& p) {
    return cv::Point(static_cast<int>(std::lround(((p.x() - o.x()) * ppm + kMargin) * k)),
                     static_cast<int>(std::lround(((top - p.y()) * ppm + kMargin) * k)));
  };
  std::vector<cv::Point> pts;
  const std::int64_t cell = lanes_.CellId(i, j);

  auto [l0, l1] = lanes_.Items(cell);
  for (const int* it = l0; it != l1; ++it) {
    const Lane& ln = map_.lanes[*it];
    if (ln.shape.size() < 2) continue;
    const Polyline poly = StripPolygon(ln.shape, ln.width);
    pts.clear();
    for (const Vec2& p : poly) pts.push_back(to_px(p));
    const cv::Point* data = pts.data();
    const int count = static_cast<int>(pts.size());
    // One polygon per call: fillPoly fills several contours even-odd, which would punch
    // holes where lanes overlap (junctions).
    cv::fillPoly(road, &data, &count, 1, cv::Scalar(255), cv::LINE_8, kShift);
  }

  auto [m0, m1] = markings_.Items(cell);
  // Broken first, then solid, so solid wins where they touch.
  for (int pass = 0; pass < 2; ++pass) {
    const MarkingType want = pass == 0 ? MarkingType::Broken : MarkingType::Solid;
    const std::uint8_t value = pass == 0 ? spec_.marking_broken : spec_.marking_solid;
    for (const int* it = m0; it != m1; ++it) {
      const LaneMarking& m = map_.markings[*it];
      if (m.type != want || m.line.size() < 2) continue;
      pts.clear();
      for (const Vec2& p : m.line) pts.push_back(to_px(p));
      const cv::Point* data = pts.data();
      const int count = static_cast<int>(pts.size());
      cv::polylines(lane, &data, &count, 1, false, cv::Scalar(value), spec_.marking_width_px, cv::LINE_8, kShift);
    }
  }
}

const StaticTileCache::Tile& StaticTileCache::GetTile(int i, int j) {
  const std::int64_t id = lanes_.CellId(i, j);
  ++clock_;
  for (Tile& t : tiles_)
    if (t.id == id) {
      t.last_used = clock_;
      return t;
    }
  Tile* slot = nullptr;
  if (static_cast<int>(tiles_.size()) < capacity_) {
    tiles_.emplace_back();
    slot = &tiles_.back();
  } else {
    slot = &*std::min_element(tiles_.begin(), tiles_.end(),
                              [](const Tile& a, const Tile& b) { return a.last_used < b.last_used; });
  }
  slot->id = id;
  slot->last_used = clock_;
  RasteriseTile(i, j, scratch_road_, scratch_lane_);
  const cv::Mat planes[2] = {scratch_road_, scratch_lane_};
  cv::merge(planes, 2, slot->both);  // reuses the evicted tile's memory
  ++rasterised_;
  return *slot;
}

void StaticTileCache::Render(const Pose2& ego, std::uint8_t* road, std::uint8_t* lane) {
  const int w = spec_.width, h = spec_.height;
  if (road) std::memset(road, 0, static_cast<std::size_t>(w) * h);
  if (lane) std::memset(lane, 0, static_cast<std::size_t>(w) * h);
  if ((!road && !lane) || lanes_.empty()) return;

  const BevFrame frame(spec_, ego);
  Bounds fp;
  bool any = false;
  const cv::Point2f corners[4] = {{-0.5f, -0.5f}, {w - 0.5f, -0.5f}, {w - 0.5f, h - 0.5f}, {-0.5f, h - 0.5f}};
  Polyline world(4);
  for (int k = 0; k < 4; ++k) world[k] = frame.ToWorld(corners[k]);
  ExtendBounds(fp, any, world);

  const double ppm = spec_.pixels_per_meter;
  const double s = frame.sin_yaw(), c = frame.cos_yaw();
  const double m = kMargin;
  const int n = tile_pixels();
  int i0, i1, j0, j1;
  lanes_.CellRange(fp, i0, i1, j0, j1);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::int64_t cell = lanes_.CellId(i, j);
      auto [l0, l1] = lanes_.Items(cell);
      auto [m0, m1] = markings_.Items(cell);
      if (l0 == l1 && m0 == m1) continue;  // nothing drawn in this tile
      const Vec2 o = lanes_.CellOrigin(i, j);
      const double A = o.x() - ego.x, B = o.y() + tile_m_ - ego.y;
      // Tile pixel (u, v) -> BEV pixel (col, row); see BevFrame::ToPixel.
      const double M[2][3] = {{s, c, spec_.ego_col + ppm * (A * s - B * c) - m * s - m * c},
                              {-c, s, spec_.ego_row() - ppm * (A * c + B * s) + m * c - m * s}};
      // Destination rectangle covered by this tile.
      float cmin = 1e30f, cmax = -1e30f, rmin = 1e30f, rmax = -1e30f;
      for (const auto& [u, v] :
           {std::pair{-0.5, -0.5}, std::pair{n - 0.5, -0.5}, std::pair{n - 0.5, n - 0.5}, std::pair{-0.5, n - 0.5}}) {
        const float cc = static_cast<float>(M[0][0] * u + M[0][1] * v + M[0][2]);
        const float rr = static_cast<float>(M[1][0] * u + M[1][1] * v + M[1][2]);
        cmin = std::min(cmin, cc);
        cmax = std::max(cmax, cc);
        rmin = std::min(rmin, rr);
        rmax = std::max(rmax, rr);
      }
      const int x0 = std::max(0, static_cast<int>(std::floor(cmin)));
      const int y0 = std::max(0, static_cast<int>(std::floor(rmin)));
      const int x1 = std::min(w, static_cast<int>(std::ceil(cmax)) + 1);
      const int y1 = std::min(h, static_cast<int>(std::ceil(rmax)) + 1);
      if (x1 <= x0 || y1 <= y0) continue;
      const Tile& t = GetTile(i, j);
      SampleTile(t, M, x0, y0, x1, y1, road, lane);
    }
  }
}

void StaticTileCache::SampleTile(const Tile& t, const double M[2][3], int x0, int y0, int x1, int y1,
                                 std::uint8_t* road, std::uint8_t* lane) const {
  // Nearest-neighbour inverse mapping of BEV pixels into the tile (a rotation, so the inverse
  // is the transpose), in 16.16 fixed point along each row. Pixels mapping outside the tile
  // are left untouched. (cv::warpAffine measured 73 us per plane here, this ~10x less.)
  const int n = tile_pixels(), w = spec_.width;
  const double s = M[0][0], c = M[0][1], tx = M[0][2], ty = M[1][2];
  const std::uint16_t* src = t.both.ptr<std::uint16_t>();
  constexpr double kOne = 65536.0;
  auto clip = [n](double f0, double df, double& lo, double& hi) {
    if (std::abs(df) < 1e-12) {
      if (f0 < 0 || f0 >= n) hi = lo - 1;
      return;
    }
    const double a = -f0 / df, b = (n - f0) / df;
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  };
  for (int row = y0; row < y1; ++row) {
    // Tile coordinates (+0.5 so that flooring rounds to nearest) at column x0.
    const double fu = s * (x0 - tx) - c * (row - ty) + 0.5;
    const double fv = c * (x0 - tx) + s * (row - ty) + 0.5;
    double lo = 0, hi = x1 - x0 - 1;
    clip(fu, s, lo, hi);
    clip(fv, c, lo, hi);
    if (lo > hi) continue;
    const int k0 = std::max(0, static_cast<int>(std::floor(lo)) - 1);
    const int k1 = std::min(x1 - x0 - 1, static_cast<int>(std::ceil(hi)) + 1);
    std::int32_t U = static_cast<std::int32_t>(std::lround((fu + s * k0) * kOne));
    std::int32_t V = static_cast<std::int32_t>(std::lround((fv + c * k0) * kOne));
    const std::int32_t dU = static_cast<std::int32_t>(std::lround(s * kOne));
    const std::int32_t dV = static_cast<std::int32_t>(std::lround(c * kOne));
    auto inside = [&](int k) {
      const std::int32_t u = (U + dU * (k - k0)) >> 16, v = (V + dV * (k - k0)) >> 16;
      return static_cast<unsigned>(u) < static_cast<unsigned>(n) && static_cast<unsigned>(v) < static_cast<unsigned>(n);
    };
    // The samples inside the tile form one run: trim the slack to it exactly.
    int ka = k0, kb = k1;
    while (ka <= kb && !inside(ka)) ++ka;
    while (kb >= ka && !inside(kb)) --kb;
    if (ka > kb) continue;
    U += dU * (ka - k0);
    V += dV * (ka - k0);
    const std::size_t base = static_cast<std::size_t>(row) * w + x0;
    if (road && lane) {
      std::uint8_t* rd = road + base;
      std::uint8_t* ld = lane + base;
      for (int k = ka; k <= kb; ++k, U += dU, V += dV) {
        const std::uint16_t px = src[(V >> 16) * n + (U >> 16)];
        rd[k] = static_cast<std::uint8_t>(px & 0xff);
        ld[k] = static_cast<std::uint8_t>(px >> 8);
      }
    } else {
      for (int k = ka; k <= kb; ++k, U += dU, V += dV) {
        const std::uint16_t px = src[(V >> 16) * n + (U >> 16)];
        if (road) road[base + k] = static_cast<std::uint8_t>(px & 0xff);
        if (lane) lane[base + k] = static_cast<std::uint8_t>(px >> 8);
      }
    }
  }
}

}  // namespace sd
