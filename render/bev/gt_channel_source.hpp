// GT channel sources: ChannelSource adapters (core/channel_source.hpp) that copy planes of one
// shared BevRasterizer, which renders once per tick however many sources read from it.
// Keys: road (1 plane), lane (1), route (1), vehicles (4), pedestrians (4), stop_zone (4).
// Sources: gt for every key; gt_binary for stop_zone (4 planes, each all 255 where the ego
// was affected by a red light at that history time, else 0).
#pragma once

#include <memory>
#include <string>

#include "core/channel_key.hpp"
#include "core/channel_source.hpp"
#include "render/bev/bev_rasterizer.hpp"

namespace sd {

// `source` is gt or (stop_zone) gt_binary, else std::invalid_argument; `rasterizer` must not be null.
std::unique_ptr<ChannelSource> MakeGtChannelSource(ChannelKey key, SourceKind source,
                                                   std::shared_ptr<BevRasterizer> rasterizer);

}  // namespace sd
