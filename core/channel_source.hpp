// ChannelSource: fills some planes of the observation (e.g. the 4 vehicle history planes)
// from one tick's data, as plain uint8 buffers (H x W each, row-major, channel-first).
// The observation is composed of one source per SPEC.md channel key (road, lane, route,
// vehicles, pedestrians, stop_zone); later issues swap a key's source from config.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/road_map.hpp"
#include "core/route.hpp"
#include "core/world_state.hpp"

namespace sd {

// What a source may read in one tick.
struct TickContext {
  const RoadMap* map = nullptr;
  const Route* route = nullptr;
  const WorldState* world = nullptr;
  int route_index = 0;      // index of the ego's current route waypoint
  int next_stop_sign = -1;  // stop line of the next unsatisfied stop sign, -1 none
};

class ChannelSource {
 public:
  virtual ~ChannelSource() = default;
  virtual const std::string& key() const = 0;  // SPEC.md channel key
  virtual int num_planes() const = 0;          // planes written
  // Called once per tick in order, before Fill, so sources can keep their own history.
  virtual void Observe(const TickContext& ctx) = 0;
  // Writes num_planes() planes of height*width bytes starting at `planes`.
  virtual void Fill(const TickContext& ctx, std::uint8_t* planes, int height, int width) = 0;
  // Clears history at episode start.
  virtual void Reset() = 0;
};

}  // namespace sd
