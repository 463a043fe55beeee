#include "render/bev/bev_rasterizer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/imgproc.hpp>

#include "core/config_error.hpp"
#include "render/bev/gt_channel_source.hpp"
#include "tests/render/bev_test_scenes.hpp"

namespace sd {
namespace {

constexpr int kW = 192, kH = 192, kP = kW * kH;

struct Bev {
  std::vector<std::uint8_t> data = std::vector<std::uint8_t>(bev::kNumPlanes * kP);
  cv::Mat plane(int k) { return cv::Mat(kH, kW, CV_8UC1, data.data() + k * kP); }
  int count(int k) { return cv::countNonZero(plane(k)); }
  cv::Rect box(int k) {
    std::vector<cv::Point> nz;
    cv::findNonZero(plane(k), nz);
    return nz.empty() ? cv::Rect() : cv::boundingRect(nz);
  }
  cv::Point2d centroid(int k) {
    const cv::Moments m = cv::moments(plane(k), true);
    return {m.m10 / m.m00, m.m01 / m.m00};
  }
  std::uint8_t at(int k, int col, int row) { return data[k * kP + row * kW + col]; }
  bool same(int a, int b) { return std::memcmp(&data[a * kP], &data[b * kP], kP) == 0; }
};

TickContext Ctx(const RoadMap& map, const WorldState& w, const Route* route = nullptr) {
  TickContext c;
  c.map = &map;
  c.world = &w;
  c.route = route;
  return c;
}

TEST(BevSpec, DefaultsFollowSpec) {
  const BevSpec s = DefaultBevSpec();
  EXPECT_EQ(s.width, 192);
  EXPECT_EQ(s.height, 192);
  EXPECT_EQ(s.ego_row(), 152);
  EXPECT_EQ(s.history_depth(), 16);
  const Pose2 ego{0, 0, 0};
  const cv::Point2f p = WorldToPixel(s, ego, Vec2(10, -2));  // 10 m ahead, 2 m right
  EXPECT_FLOAT_EQ(p.x, 106.f);
  EXPECT_FLOAT_EQ(p.y, 102.f);
  const BevFrame f(s, Pose2{5, 7, 0.7});
  const Vec2 q = f.ToWorld(f.ToPixel(Vec2(12.3, -4.5)));
  EXPECT_NEAR(q.x(), 12.3, 1e-4);
  EXPECT_NEAR(q.y(), -4.5, 1e-4);
}

TEST(BevRasterizer, VehicleLandsOnTheRightPixels) {
  const RoadMap map = test::StraightRoad();
  BevRasterizer r(map);
  WorldState w;
  w.actors.push_back(test::MakeActor(1, ActorKind::Vehicle, {10, -2}, 0, 4.5, 1.8));
  const TickContext c = Ctx(map, w);
  r.Observe(c);
  Bev b;
  r.Render(c, b.data.data());
  const cv::Point2d ctr = b.centroid(bev::kVehicles + 3);
  EXPECT_NEAR(ctr.x, 106, 0.6);
  EXPECT_NEAR(ctr.y, 102, 0.6);
  const cv::Rect box = b.box(bev::kVehicles + 3);
  EXPECT_NEAR(box.height, 4.5 * 5, 1.6);  // along the ego's forward axis
  EXPECT_NEAR(box.width, 1.8 * 5, 1.6);
  EXPECT_EQ(b.at(bev::kVehicles + 3, 106, 102), 255);
  EXPECT_EQ(b.count(bev::kPedestrians + 3), 0);
}

TEST(BevRasterizer, EgoYawRotatesTheScene) {
  const RoadMap map = test::StraightRoad();
  BevRasterizer r(map);
  WorldState w;
  w.ego.pose = Pose2{50, 20, kPi / 2};                                                      // facing north
  w.actors.push_back(test::MakeActor(1, ActorKind::Vehicle, {50, 30}, kPi / 2, 4.5, 1.8));  // north
  w.actors.push_back(test::MakeActor(2, ActorKind::Pedestrian, {53, 20}, 0, 0.5, 0.5));     // east
  const TickContext c = Ctx(map, w);
  r.Observe(c);
  Bev b;
  r.Render(c, b.data.data());
  const cv::Point2d v = b.centroid(bev::kVehicles + 3);
  EXPECT_NEAR(v.x, 96, 0.6);  // straight above the ego
  EXPECT_NEAR(v.y, 102, 0.6);
  EXPECT_GT(b.box(bev::kVehicles + 3).height, b.box(bev::kVehicles + 3).width);  // points up
  const cv::Point2d p = b.centroid(bev::kPedestrians + 3);
  EXPECT_NEAR(p.x, 96 + 15, 0.6);  // east = right when facing north
  EXPECT_NEAR(p.y, 152, 0.6);
  // The east-west road now runs vertically through the ego... at y=+-1.6 m from y=0, i.e.
  // 18.4 to 21.6 m behind the ego: out of view (8 m behind). Nothing on the road plane there.
  EXPECT_EQ(b.count(bev::kRoad), 0);
}

TEST(BevRasterizer, ChannelOrder) {
  RoadMap map = test::StraightRoad();
  const int sl = test::AddStopLine(map, test::AddLane(map, {Vec2(0, 10), Vec2(20, 10)}), LinkControl::Signal);
  BevRasterizer r(map);
  WorldState w;
  w.stop_lines.assign(map.stop_lines.size(), SignalState::None);
  w.stop_lines[sl] = SignalState::Red;
  w.actors.push_back(test::MakeActor(1, ActorKind::Vehicle, {10, -5}, 0, 4.5, 1.8));
  w.actors.push_back(test::MakeActor(2, ActorKind::Pedestrian, {10, 5}, 0, 0.5, 0.5));
  const Route route = test::StraightRoute({0, -1.6}, 0, 200);
  const TickContext c = Ctx(map, w, &route);
  r.Observe(c);
  Bev b;
  r.Render(c, b.data.data());
  // Road under the ego, solid centre marking 1.6 m left (8 px) of the ego's lane centre.
  EXPECT_EQ(b.at(bev::kRoad, 96, 152), 255);
  EXPECT_EQ(b.at(bev::kRoute, 96, 100), 255);
  EXPECT_EQ(b.at(bev::kRoute, 96 + 20, 100), 0);
  // Ego at (0, 0) facing east: the solid line y = 0 is column 96, broken y = -3.2 is col 112.
  EXPECT_EQ(b.at(bev::kLane, 96, 100), 255);
  EXPECT_EQ(b.at(bev::kLane, 112, 100), 120);
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(b.count(bev::kVehicles + k), 0);
    EXPECT_GT(b.count(bev::kPedestrians + k), 0);
    EXPECT_GT(b.count(bev::kStopLines + k), 0);
  }
  // Vehicle right of the ego, pedestrian left.
  EXPECT_GT(b.centroid(bev::kVehicles + 3).x, 96 + 20);
  EXPECT_LT(b.centroid(bev::kPedestrians + 3).x, 96 - 20);
}

TEST(BevRasterizer, HistoryShowsOlderPositionsAndIsClampedAtStart) {
  const RoadMap map = test::StraightRoad();
  BevRasterizer r(map);
  WorldState w;
  Bev b;
  for (int t = 0; t < 20; ++t) {
    w.tick = t;
    w.actors = {test::MakeActor(1, ActorKind::Vehicle, {double(t), -5}, 0, 4.5, 1.8)};
    const TickContext c = Ctx(map, w);
    r.Observe(c);
    r.Observe(c);  // a second source forwarding the same tick: ignored
    r.Render(c, b.data.data());
    if (t == 0) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(b.same(bev::kVehicles + k, bev::kVehicles + 3));
      }
      EXPECT_GT(b.count(bev::kVehicles), 0);
    }
  }
  // Current x = 19; offsets -6, -11, -16 -> x = 14, 9, 4 (5 px per metre, forward = up).
  const double rows[4] = {152 - 5 * 4.0, 152 - 5 * 9.0, 152 - 5 * 14.0, 152 - 5 * 19.0};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(b.centroid(bev::kVehicles + k).y, rows[k], 0.6) << k;
  EXPECT_EQ(r.history_size(), 16);

  // Reset: clamped again.
  r.Reset();
  w.tick = 0;
  r.Observe(Ctx(map, w));
  r.Render(Ctx(map, w), b.data.data());
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(b.same(bev::kVehicles + k, bev::kVehicles + 3));
}

TEST(BevRasterizer, PastBoxesAreDrawnInTheCurrentEgoFrame) {
  const RoadMap map = test::StraightRoad();
  BevRasterizer r(map);
  WorldState w;
  Bev b;
  // A parked car at x = 20; the ego drives east 1 m per tick.
  for (int t = 0; t < 16; ++t) {
    w.tick = t;
    w.ego.pose = Pose2{double(t), 0, 0};
    w.actors = {test::MakeActor(1, ActorKind::Vehicle, {20, -5}, 0, 4.5, 1.8)};
    r.Observe(Ctx(map, w));
  }
  r.Render(Ctx(map, w), b.data.data());
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(b.same(bev::kVehicles + k, bev::kVehicles + 3));
  EXPECT_NEAR(b.centroid(bev::kVehicles + 3).y, 152 - 5 * 5.0, 0.6);
}

// Vehicle pixels of one car `ahead` m in front of the ego, drawn with `spec`.
int VehiclePixels(const BevSpec& spec, double ahead) {
  const RoadMap map = test::StraightRoad();
  BevRasterizer r(map, spec);
  WorldState w;
  w.actors = {test::MakeActor(1, ActorKind::Vehicle, {ahead, 0}, 0, 4.5, 1.8)};
  r.Observe(Ctx(map, w));
  Bev b;
  r.Render(Ctx(map, w), b.data.data());
  return b.count(bev::kVehicles + 3);
}

TEST(BevRasterizer, ObjectRangeIsApplied) {
  // The default range (39 m) reaches past the image (30 m ahead), so a shorter one is
  // tested: both cars are inside the image, only the one within range is drawn.
  BevSpec spec = DefaultBevSpec();
  spec.object_range = 20;
  EXPECT_GT(VehiclePixels(spec, 15), 100);
  EXPECT_EQ(VehiclePixels(spec, 25), 0);
  spec.object_range = 30;
  EXPECT_GT(VehiclePixels(spec, 25), 100);
}

TEST(BevRasterizer, PedestrianBoxesAreEnlargedWithAMinimum) {
  const RoadMap map = test::StraightRoad();
  BevRasterizer r(map);
  WorldState w;
  w.actors = {test::MakeActor(1, ActorKind::Pedestrian, {10, 0}, 0, 0.3, 0.3),
              test::MakeActor(2, ActorKind::Pedestrian, {10, 10}, 0, 1.0, 0.6)};
  r.Observe(Ctx(map, w));
  Bev b;
  r.Render(Ctx(map, w), b.data.data());
  cv::Mat p = b.plane(bev::kPedestrians + 3);
  std::vector<cv::Point> nz;
  cv::findNonZero(p(cv::Rect(0, 0, 96 - 20, 192)), nz);  // the one at y = +10 (left)
  const cv::Rect big = cv::boundingRect(nz);
  EXPECT_NEAR(big.height, 2.0 * 5, 1.6);  // 1.0 m x2 = 2 m long
  EXPECT_NEAR(big.width, 1.6 * 5, 1.6);   // 0.6 m x2 = 1.2 m -> min 1.6 m
  nz.clear();
  cv::findNonZero(p(cv::Rect(80, 0, 32, 192)), nz);
  const cv::Rect small = cv::boundingRect(nz);
  EXPECT_NEAR(small.height, 1.6 * 5, 1.6);
  EXPECT_NEAR(small.width, 1.6 * 5, 1.6);
}

// Three signal stop lines ahead of the ego on lanes at y = -10, 0, 10, stopping at x = 20.
struct LightScene {
  RoadMap map;
  int lanes[3], lines[3];
  LightScene() {
    for (int k = 0; k < 3; ++k) {
      lanes[k] = test::AddLane(map, {Vec2(-10, 10.0 * (k - 1)), Vec2(20, 10.0 * (k - 1))});
      lines[k] = test::AddStopLine(map, lanes[k], LinkControl::Signal);
    }
  }
};

TEST(BevRasterizer, StopLineValuesFollowTheSignalState) {
  LightScene s;
  BevRasterizer r(s.map);
  WorldState w;
  w.stop_lines = {SignalState::Green, SignalState::Yellow, SignalState::Red};
  r.Observe(Ctx(s.map, w));
  Bev b;
  r.Render(Ctx(s.map, w), b.data.data());
  const int row = 152 - 100;                               // x = 20
  EXPECT_EQ(b.at(bev::kStopLines + 3, 96 + 50, row), 80);  // y = -10: right
  EXPECT_EQ(b.at(bev::kStopLines + 3, 96, row), 170);
  EXPECT_EQ(b.at(bev::kStopLines + 3, 96 - 50, row), 255);  // y = +10: left
  // The line is about 6 px thick along the direction of travel.
  int thick = 0;
  for (int rr = row - 6; rr <= row + 6; ++rr) thick += b.at(bev::kStopLines + 3, 96, rr) > 0;
  EXPECT_NEAR(thick, 6, 1);

  w.tick = 1;
  w.stop_lines = {SignalState::None, SignalState::None, SignalState::None};
  r.Observe(Ctx(s.map, w));
  r.Render(Ctx(s.map, w), b.data.data());
  EXPECT_EQ(b.count(bev::kStopLines + 3), 0);
  EXPECT_GT(b.count(bev::kStopLines + 0), 0);  // history still shows tick 0
}

TEST(BevRasterizer, SharedLaneDrawsTheRouteLinkElseTheMostRestrictive) {
  RoadMap map;
  const int lane = test::AddLane(map, {Vec2(-10, 0), Vec2(20, 0)});
  const int a = test::AddStopLine(map, lane, LinkControl::Signal);   // e.g. straight
  const int bb = test::AddStopLine(map, lane, LinkControl::Signal);  // e.g. left turn
  BevRasterizer r(map);
  WorldState w;
  w.stop_lines.assign(2, SignalState::Green);
  w.stop_lines[bb] = SignalState::Red;
  Bev b;
  r.Observe(Ctx(map, w));
  r.Render(Ctx(map, w), b.data.data());
  EXPECT_EQ(b.at(bev::kStopLines + 3, 96, 52), 255);

  Route route = test::StraightRoute({0, 0}, 0, 60);
  route.stops.push_back({a, 20.0});
  w.tick = 1;
  r.Observe(Ctx(map, w, &route));
  r.Render(Ctx(map, w, &route), b.data.data());
  EXPECT_EQ(b.at(bev::kStopLines + 3, 96, 52), 80);
}

// Stop-line pixels of a red light `ahead` m in front of the ego, drawn with `spec`.
int RedLightPixels(const BevSpec& spec, double ahead) {
  RoadMap map;
  const int lane = test::AddLane(map, {Vec2(-10, 0), Vec2(60, 0)});
  test::AddStopLine(map, lane, LinkControl::Signal);  // at x = 60
  BevRasterizer r(map, spec);
  WorldState w;
  w.stop_lines = {SignalState::Red};
  w.ego.pose = Pose2{60 - ahead, 0, 0};  // facing the line
  r.Observe(Ctx(map, w));
  Bev b;
  r.Render(Ctx(map, w), b.data.data());
  return b.count(bev::kStopLines + 3);
}

TEST(BevRasterizer, LightsBeyondTheLightDistanceAreNotDrawn) {
  // The default distance (50 m) reaches past the image, so a shorter one is tested: the
  // line is inside the image both times, and drawn only within the distance.
  BevSpec spec = DefaultBevSpec();
  spec.light_distance = 20;
  EXPECT_GT(RedLightPixels(spec, 15), 0);
  EXPECT_EQ(RedLightPixels(spec, 25), 0);
  spec.light_distance = 30;
  EXPECT_GT(RedLightPixels(spec, 25), 0);
}

TEST(BevRasterizer, StopSignZoneIsDrawnWhileActive) {
  RoadMap map;
  const int lane = test::AddLane(map, {Vec2(-10, 0), Vec2(20, 0)});
  const int sl = test::AddStopLine(map, lane, LinkControl::Stop);
  BevRasterizer r(map);
  WorldState w;
  w.stop_lines = {SignalState::None};
  TickContext c = Ctx(map, w);
  c.next_stop_sign = sl;
  r.Observe(c);
  Bev b;
  r.Render(c, b.data.data());
  // Zone: x in [16, 20] -> rows 52..72, across the lane width 3.2 m -> cols 88..104.
  EXPECT_EQ(b.at(bev::kStopLines + 3, 96, 62), 255);
  EXPECT_EQ(b.at(bev::kStopLines + 3, 96, 80), 0);
  EXPECT_NEAR(b.count(bev::kStopLines + 3), 4 * 5 * 3.2 * 5, 60);
  for (int t = 1; t <= 6; ++t) {
    w.tick = t;
    c.next_stop_sign = -1;  // satisfied
    r.Observe(c);
  }
  r.Render(c, b.data.data());
  EXPECT_EQ(b.count(bev::kStopLines + 3), 0);
  EXPECT_EQ(b.count(bev::kStopLines + 2), 0);  // -6 is tick 1
  EXPECT_GT(b.count(bev::kStopLines + 1), 0);  // clamped to tick 0
}

TEST(BevRasterizer, RedLightAffectedForGtBinary) {
  RoadMap map;
  const int lane = test::AddLane(map, {Vec2(-10, 0), Vec2(30, 0)});
  const int sl = test::AddStopLine(map, lane, LinkControl::Signal);  // at x = 30
  Route route = test::StraightRoute({0, 0}, 0, 60);
  route.stops.push_back({sl, 30.0});
  auto r = std::make_shared<BevRasterizer>(map);
  auto src = MakeGtChannelSource(ChannelKey::StopZone, SourceKind::GtBinary, r);
  ASSERT_EQ(src->num_planes(), 4);
  std::vector<std::uint8_t> planes(4 * kP);
  WorldState w;
  w.stop_lines = {SignalState::Red};
  auto run = [&](double x, SignalState st) {
    ++w.tick;
    w.ego.pose = Pose2{x, 0, 0};
    w.stop_lines[0] = st;
    TickContext c = Ctx(map, w, &route);
    c.route_index = static_cast<int>(x);
    src->Observe(c);
    src->Fill(c, planes.data(), kH, kW);
    return planes[3 * kP + 1234];
  };
  EXPECT_EQ(run(5, SignalState::Red), 0);     // 25 m ahead: too far
  EXPECT_EQ(run(13, SignalState::Red), 255);  // 17 m
  EXPECT_EQ(run(14, SignalState::Yellow), 255);
  EXPECT_EQ(run(15, SignalState::Green), 0);
  EXPECT_EQ(run(31, SignalState::Red), 0);  // crossed
  // Plane 0 (t-16 clamped to the oldest tick) was not affected.
  EXPECT_EQ(planes[0], 0);
}

TEST(GtChannelSource, FactoryKeysPlanesAndErrors) {
  const RoadMap map = test::StraightRoad();
  auto r = std::make_shared<BevRasterizer>(map);
  const std::pair<ChannelKey, int> keys[] = {{ChannelKey::Road, 1},        {ChannelKey::Lane, 1},
                                             {ChannelKey::Route, 1},       {ChannelKey::Vehicles, 4},
                                             {ChannelKey::Pedestrians, 4}, {ChannelKey::StopZone, 4}};
  for (auto [k, n] : keys) {
    auto s = MakeGtChannelSource(k, SourceKind::Gt, r);
    EXPECT_EQ(s->key(), ChannelKeyName(k));
    EXPECT_EQ(s->num_planes(), n);
  }
  // Only gt, and gt_binary for stop_zone, are ground-truth sources.
  EXPECT_EQ(MakeGtChannelSource(ChannelKey::StopZone, SourceKind::GtBinary, r)->num_planes(), 4);
  EXPECT_THROW(MakeGtChannelSource(ChannelKey::Road, SourceKind::GtBinary, r), std::invalid_argument);
  EXPECT_THROW(MakeGtChannelSource(ChannelKey::StopZone, SourceKind::Predicted, r), std::invalid_argument);
  EXPECT_THROW(MakeGtChannelSource(ChannelKey::Road, SourceKind::Gt, nullptr), std::invalid_argument);
}

TEST(GtChannelSource, SourcesCopyTheSharedRender) {
  const RoadMap map = test::StraightRoad();
  auto r = std::make_shared<BevRasterizer>(map);
  std::vector<std::unique_ptr<ChannelSource>> sources;
  for (ChannelKey k : AllChannelKeys()) sources.push_back(MakeGtChannelSource(k, SourceKind::Gt, r));
  WorldState w;
  w.actors = {test::MakeActor(1, ActorKind::Vehicle, {10, -5}, 0.3, 4.5, 1.8),
              test::MakeActor(2, ActorKind::Pedestrian, {8, 5}, 0, 0.5, 0.5)};
  const Route route = test::StraightRoute({0, -1.6}, 0, 200);
  std::vector<std::uint8_t> obs(bev::kNumPlanes * kP);
  Bev ref;
  for (int t = 0; t < 3; ++t) {
    w.tick = t;
    w.ego.pose.x = t;
    const TickContext c = Ctx(map, w, &route);
    for (auto& s : sources) s->Observe(c);
    std::uint8_t* dst = obs.data();
    for (auto& s : sources) {
      s->Fill(c, dst, kH, kW);
      dst += s->num_planes() * kP;
    }
    r->Render(c, ref.data.data());
  }
  EXPECT_EQ(r->history_size(), 3);
  EXPECT_EQ(obs, ref.data);
  EXPECT_THROW(sources[0]->Fill(Ctx(map, w), obs.data(), 100, 100), std::invalid_argument);
}

}  // namespace
}  // namespace sd
