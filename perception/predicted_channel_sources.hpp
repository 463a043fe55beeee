// Predicted channel sources: ChannelSource adapters (core/channel_source.hpp) that fill a
// channel from the learned predictors of one PerceptionStack shared by all of an env's
// predicted sources (as the GT sources share one BevRasterizer). They read no privileged
// state: only the env's sensors (through the stack), the route's GNSS targets and the map's geo.
// Keys and sources (SPEC.md "Observation channel sources"):
//   road, lane (1 plane), vehicles, pedestrians (4 history planes): "predicted" (the BEV model)
//   route (1): "predicted" (the route generator), "heatmap" (Gaussian at the next target)
//   stop_zone (4): "predicted_binary" (each plane all 255 where the stop model said "affected
//   by a red light" at that history time, else 0)
#pragma once

#include <memory>
#include <string>

#include "core/channel_key.hpp"
#include "core/channel_source.hpp"
#include "perception/perception_stack.hpp"

namespace sd {

// Loads what the source needs into `stack` (once per model). Throws ConfigError naming
// observation.<key> when the stack cannot serve it (no cameras, a class the BEV model lacks,
// ...), std::invalid_argument for a pair that is not a predicted source (core/channel_key.hpp
// says which are). `stack` must not be null.
std::unique_ptr<ChannelSource> MakePredictedChannelSource(ChannelKey key, SourceKind source,
                                                          std::shared_ptr<PerceptionStack> stack);

}  // namespace sd
