// ChannelKey and SourceKind: the observation's channel keys and where each channel comes from
// (SPEC.md "Observation channel sources"), with the one table that says how many BEV planes
// each (key, source) pair gives and which pairs are allowed. Config files spell them as the
// names below; everything past the config reader switches on the enums.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace sd {

// In the stacked BEV's order (SPEC.md channel order): road, route, lane, vehicles, pedestrians,
// stop_zone.
enum class ChannelKey { Road, Route, Lane, Vehicles, Pedestrians, StopZone };
inline constexpr int kNumChannelKeys = 6;

enum class SourceKind {
  Gt,                 // privileged, from the rasterizer
  GtBinary,           // stop_zone: each history plane all ones when affected by a red light (privileged)
  Predicted,          // the learned predictor (BEV model, route generator)
  Heatmap,            // route: a Gaussian at the next GNSS target
  PredictedBinary,    // stop_zone: as gt_binary, from the stop classifier
  MeasurementBinary,  // stop_zone: no planes; "affected by a red light" as one extra measurement
  Off,                // the channel is removed from the input
};

// Every key in stacked order.
const std::array<ChannelKey, kNumChannelKeys>& AllChannelKeys();

const char* ChannelKeyName(ChannelKey key);   // "road", ..., "stop_zone"
const char* SourceKindName(SourceKind kind);  // "gt", "gt_binary", ..., "off"
std::optional<ChannelKey> ParseChannelKey(std::string_view name);
std::optional<SourceKind> ParseSourceKind(std::string_view name);

bool SourceAllowed(ChannelKey key, SourceKind kind);
std::string AllowedSourceNames(ChannelKey key);  // "gt, gt_binary, predicted_binary, ..."
std::string ChannelKeyNames();                   // "road, route, lane, vehicles, pedestrians, stop_zone"

// BEV planes the pair gives: 1 for the static keys, 4 (history) for vehicles, pedestrians and
// stop_zone, 0 for off and measurement_binary. The pair must be allowed.
int SourcePlanes(ChannelKey key, SourceKind kind);
// Extra measurement scalars the pair adds to the measurement vector (measurement_binary: 1).
int SourceMeasurements(SourceKind kind);
// Served by the learned predictors (predicted, heatmap, predicted_binary).
bool IsPredicted(SourceKind kind);

}  // namespace sd
