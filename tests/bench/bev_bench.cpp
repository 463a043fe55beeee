// BEV rasterizer per-tick cost: Observe + Render of the 15 planes on a synthetic grid town with
// 60 vehicles and 60 pedestrians around a moving ego, signal stop lines and a route.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "render/bev/bev_rasterizer.hpp"
#include "render/bev/gt_channel_source.hpp"
#include "tests/render/bev_test_scenes.hpp"

namespace sd {
namespace {

struct Scene {
  RoadMap map;
  Route route;
  WorldState world;
  std::vector<Vec2> offsets;  // actor offsets from the ego
  Scene() {
    map = test::GridNetwork(3000, 3000, 100);
    // A signal stop line at the end of every lane of the first 400 lanes.
    for (int k = 0; k < 400; ++k) test::AddStopLine(map, k, LinkControl::Signal);
    world.stop_lines.resize(map.stop_lines.size());
    for (std::size_t k = 0; k < map.stop_lines.size(); ++k) world.stop_lines[k] = static_cast<SignalState>(1 + k % 3);
    route = test::StraightRoute({0, -1.6}, 0, 3000);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-30, 30);
    for (int k = 0; k < 120; ++k) {
      world.actors.push_back(test::MakeActor(k, k < 60 ? ActorKind::Vehicle : ActorKind::Pedestrian, {0, 0}, u(rng),
                                             k < 60 ? 4.5 : 0.5, k < 60 ? 1.8 : 0.5));
      offsets.emplace_back(u(rng), u(rng));
    }
  }
  TickContext Step(std::int64_t tick) {
    world.tick = tick;
    const double x = std::fmod(tick * 1.0, 2500.0);
    world.ego.pose = Pose2{x, -1.6, 0.02 * std::sin(tick * 0.05)};
    for (std::size_t k = 0; k < world.actors.size(); ++k)
      world.actors[k].center = world.ego.pose.position() + offsets[k] + Vec2(0.5 * std::sin(tick * 0.1 + k), 0);
    TickContext c;
    c.map = &map;
    c.route = &route;
    c.world = &world;
    c.route_index = static_cast<int>(x);
    return c;
  }
};

void BM_BevObserveRender(benchmark::State& state) {
  Scene s;
  BevRasterizer r(s.map);
  std::vector<std::uint8_t> out(bev::kNumPlanes * 192 * 192);
  std::int64_t tick = 0;
  for (auto _ : state) {
    const TickContext c = s.Step(tick++);
    r.Observe(c);
    r.Render(c, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_BevObserveRender)->Unit(benchmark::kMicrosecond);

void BM_BevRenderOnly(benchmark::State& state) {
  Scene s;
  BevRasterizer r(s.map);
  std::vector<std::uint8_t> out(bev::kNumPlanes * 192 * 192);
  for (int t = 0; t < 20; ++t) r.Observe(s.Step(t));
  const TickContext c = s.Step(19);
  for (auto _ : state) {
    r.Render(c, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_BevRenderOnly)->Unit(benchmark::kMicrosecond);

// Six GT sources over one rasterizer, as the observation composer uses them.
void BM_BevGtSources(benchmark::State& state) {
  Scene s;
  auto r = std::make_shared<BevRasterizer>(s.map);
  std::vector<std::unique_ptr<ChannelSource>> sources;
  for (ChannelKey k : AllChannelKeys()) sources.push_back(MakeGtChannelSource(k, SourceKind::Gt, r));
  std::vector<std::uint8_t> out(bev::kNumPlanes * 192 * 192);
  std::int64_t tick = 0;
  for (auto _ : state) {
    const TickContext c = s.Step(tick++);
    for (auto& src : sources) src->Observe(c);
    std::uint8_t* dst = out.data();
    for (auto& src : sources) {
      src->Fill(c, dst, 192, 192);
      dst += src->num_planes() * 192 * 192;
    }
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_BevGtSources)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sd
