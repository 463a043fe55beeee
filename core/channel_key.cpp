#include "core/channel_key.hpp"

#include <initializer_list>

namespace sd {
namespace {

using K = ChannelKey;
using S = SourceKind;

struct KeyRow {
  ChannelKey key;
  const char* name;
  int gt_planes;
  std::initializer_list<SourceKind> allowed;
};

// The one table of keys: name, planes of its gt source, allowed sources (SPEC.md).
const KeyRow kKeys[kNumChannelKeys] = {
    {K::Road, "road", 1, {S::Gt, S::Predicted, S::Off}},
    {K::Route, "route", 1, {S::Gt, S::Predicted, S::Heatmap, S::Off}},
    {K::Lane, "lane", 1, {S::Gt, S::Predicted, S::Off}},
    {K::Vehicles, "vehicles", 4, {S::Gt, S::Predicted, S::Off}},
    {K::Pedestrians, "pedestrians", 4, {S::Gt, S::Predicted, S::Off}},
    {K::StopZone, "stop_zone", 4, {S::Gt, S::GtBinary, S::PredictedBinary, S::MeasurementBinary, S::Off}},
};

struct SourceRow {
  SourceKind kind;
  const char* name;
};
const SourceRow kSources[] = {
    {S::Gt, "gt"},
    {S::GtBinary, "gt_binary"},
    {S::Predicted, "predicted"},
    {S::Heatmap, "heatmap"},
    {S::PredictedBinary, "predicted_binary"},
    {S::MeasurementBinary, "measurement_binary"},
    {S::Off, "off"},
};

const KeyRow& Row(ChannelKey key) { return kKeys[static_cast<int>(key)]; }

}  // namespace

const std::array<ChannelKey, kNumChannelKeys>& AllChannelKeys() {
  static const std::array<ChannelKey, kNumChannelKeys> keys = {K::Road,     K::Route,       K::Lane,
                                                               K::Vehicles, K::Pedestrians, K::StopZone};
  return keys;
}

const char* ChannelKeyName(ChannelKey key) { return Row(key).name; }

const char* SourceKindName(SourceKind kind) {
  for (const SourceRow& s : kSources)
    if (s.kind == kind) return s.name;
  return "?";
}

std::optional<ChannelKey> ParseChannelKey(std::string_view name) {
  for (const KeyRow& k : kKeys)
    if (name == k.name) return k.key;
  return std::nullopt;
}

std::optional<SourceKind> ParseSourceKind(std::string_view name) {
  for (const SourceRow& s : kSources)
    if (name == s.name) return s.kind;
  return std::nullopt;
}

bool SourceAllowed(ChannelKey key, SourceKind kind) {
  for (SourceKind k : Row(key).allowed)
    if (k == kind) return true;
  return false;
}

std::string AllowedSourceNames(ChannelKey key) {
  std::string out;
  for (SourceKind k : Row(key).allowed) out += (out.empty() ? "" : ", ") + std::string(SourceKindName(k));
  return out;
}

std::string ChannelKeyNames() {
  std::string out;
  for (const KeyRow& k : kKeys) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

int SourcePlanes(ChannelKey key, SourceKind kind) {
  switch (kind) {
    case S::Off:
    case S::MeasurementBinary:
      return 0;
    case S::Heatmap:
      return 1;
    default:
      return Row(key).gt_planes;
  }
}

int SourceMeasurements(SourceKind kind) { return kind == S::MeasurementBinary ? 1 : 0; }

bool IsPredicted(SourceKind kind) { return kind == S::Predicted || kind == S::Heatmap || kind == S::PredictedBinary; }

}  // namespace sd
