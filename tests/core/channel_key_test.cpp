// The channel-key table: names round-trip, plane counts follow SPEC.md's layout, and only
// the documented (key, source) pairs are allowed.
#include "core/channel_key.hpp"

#include <gtest/gtest.h>

namespace sd {
namespace {

TEST(ChannelKey, NamesRoundTrip) {
  for (ChannelKey key : AllChannelKeys()) EXPECT_EQ(ParseChannelKey(ChannelKeyName(key)), key);
  for (SourceKind kind : {SourceKind::Gt, SourceKind::GtBinary, SourceKind::Predicted, SourceKind::Heatmap,
                          SourceKind::PredictedBinary, SourceKind::MeasurementBinary, SourceKind::Off})
    EXPECT_EQ(ParseSourceKind(SourceKindName(kind)), kind);
  EXPECT_FALSE(ParseChannelKey("wheels"));
  EXPECT_FALSE(ParseSourceKind("psychic"));
  EXPECT_EQ(ChannelKeyNames(), "road, route, lane, vehicles, pedestrians, stop_zone");
}

TEST(ChannelKey, AllGtIsRoachsFifteenPlanes) {
  int planes = 0;
  for (ChannelKey key : AllChannelKeys()) planes += SourcePlanes(key, SourceKind::Gt);
  EXPECT_EQ(planes, 15);
  EXPECT_EQ(SourcePlanes(ChannelKey::StopZone, SourceKind::GtBinary), 4);
  EXPECT_EQ(SourcePlanes(ChannelKey::StopZone, SourceKind::MeasurementBinary), 0);
  EXPECT_EQ(SourcePlanes(ChannelKey::Route, SourceKind::Heatmap), 1);
  EXPECT_EQ(SourcePlanes(ChannelKey::Vehicles, SourceKind::Off), 0);
  EXPECT_EQ(SourceMeasurements(SourceKind::MeasurementBinary), 1);
  EXPECT_EQ(SourceMeasurements(SourceKind::GtBinary), 0);
}

TEST(ChannelKey, OnlyTheDocumentedPairsAreAllowed) {
  EXPECT_EQ(AllowedSourceNames(ChannelKey::Road), "gt, predicted, off");
  EXPECT_EQ(AllowedSourceNames(ChannelKey::Route), "gt, predicted, heatmap, off");
  EXPECT_EQ(AllowedSourceNames(ChannelKey::StopZone), "gt, gt_binary, predicted_binary, measurement_binary, off");
  EXPECT_FALSE(SourceAllowed(ChannelKey::Lane, SourceKind::Heatmap));
  EXPECT_FALSE(SourceAllowed(ChannelKey::Vehicles, SourceKind::GtBinary));
  EXPECT_TRUE(SourceAllowed(ChannelKey::StopZone, SourceKind::MeasurementBinary));
  EXPECT_TRUE(IsPredicted(SourceKind::Heatmap));
  EXPECT_FALSE(IsPredicted(SourceKind::GtBinary));
}

}  // namespace
}  // namespace sd
