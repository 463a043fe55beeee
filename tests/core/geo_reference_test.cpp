// Tests for core/geo_reference (PROJ): known point, round trip, offsets, errors, copies.
#include "core/geo_reference.hpp"

#include <gtest/gtest.h>

#include "core/config_error.hpp"

namespace sd {
namespace {

constexpr const char* kUtm32 = "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";

// Expected lat/lon of UTM 32N (690000 E, 5334000 N), from an independent Krueger-series
// implementation (checked against the textbook value E = 833978.557 at lat 0, 3 deg off
// the central meridian).
constexpr double kLat = 48.130869706, kLon = 11.553626688;

TEST(GeoReference, KnownUtmPointWithNetOffset) {
  GeoReference g;
  const Vec2 offset(-689000.0, -5333000.0);  // SUMO netOffset
  g.Set(offset, kUtm32);
  ASSERT_TRUE(g.valid());
  // x_map = x_projected + offset  ->  the projected point sits at map (1000, 1000).
  const LatLon ll = g.ToGeo({1000.0, 1000.0});
  EXPECT_NEAR(ll.lat, kLat, 1e-7);
  EXPECT_NEAR(ll.lon, kLon, 1e-7);
  const Vec2 back = g.FromGeo({kLat, kLon});
  EXPECT_NEAR(back.x(), 1000.0, 0.01);
  EXPECT_NEAR(back.y(), 1000.0, 0.01);
}

TEST(GeoReference, RoundTripAndNorthEast) {
  GeoReference g;
  g.Set({-689000.0, -5333000.0}, kUtm32);
  for (double x = -500; x <= 500; x += 250) {
    for (double y = -500; y <= 500; y += 250) {
      const Vec2 p = g.FromGeo(g.ToGeo({x, y}));
      EXPECT_NEAR(p.x(), x, 1e-6);
      EXPECT_NEAR(p.y(), y, 1e-6);
    }
  }
  const LatLon o = g.ToGeo({0, 0});
  EXPECT_GT(g.ToGeo({0, 100}).lat, o.lat);                    // +y is north
  EXPECT_GT(g.ToGeo({100, 0}).lon, o.lon);                    // +x is east
  EXPECT_NEAR(g.ToGeo({0, 111.2}).lat - o.lat, 0.001, 2e-5);  // ~111 km per degree
}

TEST(GeoReference, NoProjectionThrowsOnUse) {
  GeoReference g;
  EXPECT_FALSE(g.valid());
  g.Set({1, 2}, "!");
  EXPECT_FALSE(g.valid());
  EXPECT_THROW(g.ToGeo({0, 0}), ConfigError);
  EXPECT_THROW(g.FromGeo({48, 11}), ConfigError);
  g.Set({0, 0}, "");
  EXPECT_FALSE(g.valid());
  try {
    g.ToGeo({0, 0});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_FALSE(e.hint().empty());
  }
}

TEST(GeoReference, GarbledStringNamed) {
  GeoReference g;
  try {
    g.Set({0, 0}, "+proj=nosuchprojection +zone=99");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchprojection"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(g.valid());
}

TEST(GeoReference, CopiesAreIndependent) {
  GeoReference a;
  a.Set({-689000.0, -5333000.0}, kUtm32);
  GeoReference b(a);
  GeoReference c;
  c = a;
  a.Set({0, 0}, "!");
  ASSERT_TRUE(b.valid());
  ASSERT_TRUE(c.valid());
  EXPECT_NEAR(b.ToGeo({1000, 1000}).lat, kLat, 1e-7);
  EXPECT_NEAR(c.ToGeo({1000, 1000}).lon, kLon, 1e-7);
  GeoReference d(std::move(b));
  EXPECT_TRUE(d.valid());
  EXPECT_EQ(d.proj(), kUtm32);
}

}  // namespace
}  // namespace sd
