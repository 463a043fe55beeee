// BevRasterizer: the privileged 15-plane ROACH bird's-eye view (SPEC.md "Privileged BEV").
// Observe() records each tick's actors, stop-line states and stop-sign zone in a history ring;
// Render() draws road, route, lane markings and the 4-time histories of vehicles, pedestrians
// and stop lines in the current ego frame. One rasterizer is shared by the GT channel sources
// (render/bev/gt_channel_source.hpp); Planes() renders at most once per tick for all of them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/channel_source.hpp"
#include "core/history_ring.hpp"
#include "core/road_map.hpp"
#include "core/tile_grid.hpp"
#include "render/bev/bev_spec.hpp"
#include "render/bev/static_tile_cache.hpp"

namespace sd {

class BevRasterizer {
 public:
  explicit BevRasterizer(const RoadMap& map, BevSpec spec = DefaultBevSpec());

  const BevSpec& spec() const { return spec_; }
  const RoadMap& map() const { return map_; }

  // Clears the history (episode start).
  void Reset();
  // Records this tick (ctx.world, ctx.route, ctx.next_stop_sign). Idempotent per tick: a second
  // call with the same world tick is ignored, so several sources may forward their Observe.
  // A tick lower than the last one starts a new episode (implicit Reset).
  void Observe(const TickContext& ctx);
  // Writes the 15 planes (channel-first, height*width bytes each) of the current tick.
  // History planes before the first Observe are empty; early in an episode they are clamped
  // to the oldest observed tick.
  void Render(const TickContext& ctx, std::uint8_t* out15);
  // The 15 planes of this tick from an internal buffer, rendered once per (tick, ego pose,
  // route index, history state) however many sources ask.
  const std::uint8_t* Planes(const TickContext& ctx);

  // gt_binary: whether the ego was affected by a red (or yellow) light at history slot k
  // (0 = oldest of BevSpec::history, 3 = current). False before the first Observe.
  bool RedLightAffected(int slot) const;
  // Number of ticks held in the history ring (<= capacity).
  int history_size() const { return ring_.size(); }

  StaticTileCache& tiles() { return tiles_; }

 private:
  struct Box {  // pixel-independent: map frame, m
    Vec2 center;
    double c, s, hl, hw;  // cos/sin of yaw, half extents
  };
  struct Line {
    Vec2 left, right;
    std::uint8_t value;
  };
  struct Snapshot {
    std::int64_t tick = 0;
    std::vector<Box> vehicles, pedestrians;
    std::vector<Line> lights;
    bool has_zone = false;
    std::array<Vec2, 4> zone;  // stop-sign zone polygon, map frame
    bool red_affected = false;
  };

  const Snapshot* SlotSnapshot(int slot) const;
  void ComputeLights(const TickContext& ctx, Snapshot& snap);
  bool ComputeRedAffected(const TickContext& ctx) const;

  const RoadMap& map_;
  BevSpec spec_;
  StaticTileCache tiles_;
  TileGrid signal_grid_;                  // signal stop-line groups per cell
  std::vector<std::vector<int>> groups_;  // signal stop lines sharing one from_lane
  HistoryRing<Snapshot> ring_;
  std::int64_t generation_ = 0;  // bumped on every history change
  std::vector<int> scratch_;
  std::vector<cv::Point> pts_;
  std::vector<cv::Point2f> route_px_, route_simple_;

  // Planes() cache.
  std::vector<std::uint8_t> buffer_;
  bool cached_ = false;
  std::int64_t cache_generation_ = -1, cache_tick_ = 0;
  const Route* cache_route_ = nullptr;
  int cache_route_index_ = -1;
  Pose2 cache_pose_;
};

}  // namespace sd
