#include "render/camera/scene_chunk_cache.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>

#include "tests/render/bev_test_scenes.hpp"

namespace sd {
namespace {

// test::GridNetwork with one edge per road lane (so scenery is placed along them), a signalised
// stop line at the end of every eastbound lane, and its bounds.
RoadMap GridTown(double width, double height, double spacing) {
  RoadMap map = test::GridNetwork(width, height, spacing);
  const int lanes = static_cast<int>(map.lanes.size());
  for (int k = 0; k < lanes; ++k) {
    if (map.lanes[k].internal) continue;
    Edge e;
    e.id = "e" + std::to_string(k);
    e.lanes = {k};
    e.length = map.lanes[k].length;
    map.lanes[k].edge = static_cast<int>(map.edges.size());
    map.edges.push_back(e);
    const Vec2 d = map.lanes[k].shape.back() - map.lanes[k].shape.front();
    if (d.x() > 0 && std::abs(d.y()) < 1e-9) map.stop_lines[test::AddStopLine(map, k, LinkControl::Signal)].tls = 0;
  }
  map.bounds = Bounds{Vec2(-10, -10), Vec2(width + 10, height + 10)};
  map.BuildIndex();
  return map;
}

double DistanceTo(const Bounds& b, const Vec2& p) {
  const Vec2 q(std::clamp(p.x(), b.min.x(), b.max.x()), std::clamp(p.y(), b.min.y(), b.max.y()));
  return (q - p).norm();
}

// Built chunk by chunk, the town is the whole-town build: every tile's triangles, every signal
// head and every street lamp, on a town where no scenery reaches past the chunk margin.
TEST(SceneChunkCache, ChunksTogetherAreTheWholeTownBuild) {
  const RoadMap map = GridTown(640, 384, 128);
  CameraConfig config;
  config.detail = DetailLevel::High;
  const StaticScene whole = BuildStaticScene(map, config);
  SceneChunkCache cache(map, config, 1e4);  // everything in range
  const auto& chunks = cache.Update(Vec2(320, 192));
  std::size_t tris = 0, lights = 0, heads = 0;
  for (const SceneChunk* c : chunks) {
    tris += c->scene.triangles();
    lights += c->scene.street_lights.size();
    heads += c->scene.heads.size();
    for (const SceneTile& t : c->scene.tiles) {
      EXPECT_GE(t.bounds.max.x(), c->area.min.x() - 40) << "a tile far outside its chunk";
      EXPECT_LE(t.bounds.min.x(), c->area.max.x() + 40);
    }
  }
  ASSERT_GT(whole.triangles(), 20000u);
  EXPECT_EQ(tris, whole.triangles());
  EXPECT_EQ(lights, whole.street_lights.size());
  EXPECT_EQ(heads, whole.heads.size());
  EXPECT_GT(whole.heads.size(), 10u);
  EXPECT_EQ(cache.num_resident(), chunks.size());
}

// Driving over a 15 km x 11 km grid keeps the scene bounded: a few chunks resident, built
// as the ego reaches them, and never the whole town (the regression this guards against:
// the scene built, kept and looped over for the whole net).
TEST(SceneChunkCache, CityScaleNetworkStaysBounded) {
  const auto t0 = std::chrono::steady_clock::now();
  const RoadMap map = GridTown(15000, 11000, 250);
  CameraConfig config;  // medium: 120 m draw distance
  const double range = DrawDistance(config) + 16;
  SceneChunkCache cache(map, config, range);
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_LE(cache.capacity(), 25u);
  std::size_t max_triangles = 0, max_in_range = 0;
  // Along y = 0 eastwards at 15 m per tick, then up x = 2000 north.
  for (int t = 0; t < 300; ++t) {
    const Vec2 ego = t < 150 ? Vec2(t * 15.0, -1.6) : Vec2(2001.6, (t - 150) * 15.0);
    const auto& chunks = cache.Update(ego);
    ASSERT_FALSE(chunks.empty());
    EXPECT_LE(cache.num_resident(), cache.capacity());
    for (std::size_t k = 1; k < chunks.size(); ++k)  // nearest first
      EXPECT_LE(DistanceTo(chunks[k - 1]->area, ego), DistanceTo(chunks[k]->area, ego));
    EXPECT_LE(DistanceTo(chunks.back()->area, ego), range);
    max_in_range = std::max(max_in_range, chunks.size());
    max_triangles = std::max(max_triangles, cache.resident_triangles());
  }
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_GT(cache.chunks_built(), 60u);  // it moved over many chunks (4.25 km)
  EXPECT_LE(max_in_range, cache.capacity());
  // The whole town is ~ 118 x 87 chunks (about 10 M triangles at ~1,000 a chunk); what is
  // resident stays within the capacity's worth of chunks (measured: about 10,000).
  EXPECT_LT(max_triangles, 100000u);
  const double index_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double drive_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  RecordProperty("index_ms", std::to_string(index_ms));
  RecordProperty("drive_ms", std::to_string(drive_ms));
  RecordProperty("max_resident_triangles", std::to_string(max_triangles));
  EXPECT_LT(index_ms, 5000);
  EXPECT_LT(drive_ms, 10000);
}

// The same position after driving away and back builds the same chunk again.
TEST(SceneChunkCache, AChunkRebuiltAfterEvictionIsTheSame) {
  const RoadMap map = GridTown(3000, 1000, 250);
  CameraConfig config;
  SceneChunkCache cache(map, config, DrawDistance(config) + 16);
  const SceneChunk* first = cache.Update(Vec2(130, 130)).front();
  const std::vector<Vertex> before = first->scene.vertices;
  const std::uint64_t id = first->id;
  bool evicted = false;  // drive away until the first chunk is evicted
  for (double x = 400; x < 2900 && !evicted; x += 100) {
    cache.Update(Vec2(x, 130));
    evicted = std::count(cache.evicted().begin(), cache.evicted().end(), id) > 0;
  }
  EXPECT_TRUE(evicted);
  const SceneChunk* again = cache.Update(Vec2(130, 130)).front();
  EXPECT_NE(again->id, id);
  ASSERT_EQ(again->scene.vertices.size(), before.size());
  EXPECT_EQ(0, std::memcmp(again->scene.vertices.data(), before.data(), before.size() * sizeof(Vertex)));
}

}  // namespace
}  // namespace sd
