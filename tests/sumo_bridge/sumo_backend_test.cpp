// Integration tests of the SUMO backends on the bundled town01 (real SUMO).
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "sumo_bridge/sumo_sim.hpp"
#include "tests/sumo_bridge/scripted_ego.hpp"
#include "tests/temp_dir.hpp"
#include "tests/test_networks.hpp"

namespace sd {
namespace {

const std::string kTown01 = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";
const std::vector<std::string> kRouteEdges = {"A0B0", "B0B1", "B1B2", "B2A2", "A2A1"};

// Drives the ego along the route's waypoints at `speed` (no dynamics: a kinematic
// replay) and hashes what SUMO reports back.
struct EpisodeTrace {
  std::size_t hash = 0;
  int max_vehicles = 0, max_pedestrians = 0;
  int red = 0, green = 0, yellow = 0;
  std::vector<std::string> log;
};

EpisodeTrace RunEpisode(TrafficSim& sim, std::uint64_t seed, int ticks, double speed) {
  Route route = BuildRoute(sim.map(), kRouteEdges, "t");
  EgoState ego;
  auto place = [&](double s) {
    const auto& w = route.waypoints[std::min<std::size_t>(route.waypoints.size() - 1, static_cast<std::size_t>(s))];
    ego.pose = {w.position.x(), w.position.y(), w.yaw};
    ego.vx = speed;
  };
  place(5);
  sim.Reset(seed, route, ego);
  WorldState world;
  EpisodeTrace trace;
  std::hash<double> h;
  double s = 5;
  for (int t = 0; t < ticks; ++t) {
    s += speed * 0.1;
    place(s);
    sim.SetEgo(ego, s);
    sim.Step();
    sim.Read(world);
    int v = 0, p = 0;
    for (const Actor& a : world.actors) {
      (a.kind == ActorKind::Vehicle ? v : p)++;
      trace.log.push_back(std::to_string(t) + " " + std::to_string(a.uid) + " " + std::to_string(a.center.x()) + " " +
                          std::to_string(a.center.y()) + " " + std::to_string(a.length));
      trace.hash = trace.hash * 31 + h(a.center.x()) + 7 * h(a.center.y()) + a.uid;
    }
    trace.max_vehicles = std::max(trace.max_vehicles, v);
    trace.max_pedestrians = std::max(trace.max_pedestrians, p);
    for (SignalState st : world.stop_lines) {
      trace.red += st == SignalState::Red;
      trace.green += st == SignalState::Green;
      trace.yellow += st == SignalState::Yellow;
    }
  }
  return trace;
}

TrafficConfig Busy(const std::string& backend) {
  TrafficConfig c;
  c.backend = backend;
  c.vehicles = 40;
  c.pedestrians = 40;
  return c;
}

TEST(SumoBackend, LibsumoAndLibtraciGiveTheSameEpisode) {
  EpisodeTrace a, b;
  {
    auto sim = MakeTrafficSim(kTown01, Busy("libsumo"));
    a = RunEpisode(*sim, 3, 300, 5.0);
  }
  {
    auto sim = MakeTrafficSim(kTown01, Busy("libtraci"));
    EXPECT_STREQ(sim->backend_name(), "libtraci");
    b = RunEpisode(*sim, 3, 300, 5.0);
  }
  EXPECT_GT(a.max_vehicles, 0);
  EXPECT_GT(a.max_pedestrians, 0);
  EXPECT_GT(a.red, 0);
  EXPECT_GT(a.green, 0);
  EXPECT_GT(a.yellow, 0);
  for (std::size_t i = 0; i < std::min(a.log.size(), b.log.size()); ++i)
    if (a.log[i] != b.log[i]) {
      ADD_FAILURE() << a.log[i] << " vs " << b.log[i];
      break;
    }
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.max_pedestrians, b.max_pedestrians);
  EXPECT_EQ(a.red, b.red);
  EXPECT_EQ(a.max_vehicles, b.max_vehicles);
}

// What WorldState::background held over an episode (SUMO's side of the study metrics).
struct BackgroundTrace {
  int samples = 0, vehicles_matched = 0;
  double time_loss_sum = 0;  // s, last value per uid summed
  int halted = 0;            // vehicle-ticks at <= 0.1 m/s
  std::map<int, double> last_loss;
};

BackgroundTrace RunBackground(TrafficSim& sim, int ticks) {
  Route route = BuildRoute(sim.map(), kRouteEdges, "t");
  EgoState ego;
  const auto& w0 = route.waypoints[5];
  ego.pose = {w0.position.x(), w0.position.y(), w0.yaw};
  sim.Reset(7, route, ego);
  WorldState world;
  BackgroundTrace trace;
  for (int t = 0; t < ticks; ++t) {
    sim.SetEgo(ego, 5);  // the ego stands: traffic queues and waits behind it
    sim.Step();
    sim.Read(world);
    if (world.background.empty()) continue;  // sampled once a second
    ++trace.samples;
    int vehicles = 0, pedestrians = 0;
    sim.Population(&vehicles, &pedestrians);
    EXPECT_LE(static_cast<int>(world.background.size()), vehicles);
    EXPECT_GE(static_cast<int>(world.background.size()), vehicles - 5) << "tick " << t;  // a few wait to depart
    for (const BackgroundVehicle& v : world.background) {
      EXPECT_GE(v.lane, 0);
      EXPECT_GE(v.time_loss, trace.last_loss[v.uid] - 1e-9) << "SUMO's time loss only grows";
      trace.last_loss[v.uid] = v.time_loss;
      trace.halted += v.speed <= 0.1;
    }
    for (const Actor& a : world.actors) {  // every vehicle near the ego is in the background too
      if (a.kind != ActorKind::Vehicle) continue;
      const bool found = std::any_of(world.background.begin(), world.background.end(), [&](const BackgroundVehicle& v) {
        return v.lane == a.lane && v.speed == a.speed;
      });
      EXPECT_TRUE(found) << "tick " << t << ": actor " << a.uid << " is not in the background";
      ++trace.vehicles_matched;
    }
  }
  for (const auto& [uid, loss] : trace.last_loss) trace.time_loss_sum += loss;
  return trace;
}

TEST(SumoBackend, BackgroundHoldsEveryVehicleOnTheRoadWithSumosTimeLoss) {
  BackgroundTrace a, b;
  {
    auto sim = MakeTrafficSim(kTown01, Busy("libsumo"));
    a = RunBackground(*sim, 300);
  }
  {
    auto sim = MakeTrafficSim(kTown01, Busy("libtraci"));
    b = RunBackground(*sim, 300);
  }
  EXPECT_EQ(a.samples, 30);  // 300 ticks of 0.1 s: once a second
  EXPECT_EQ(b.samples, 30);
  EXPECT_GT(a.vehicles_matched, 0);
  EXPECT_GT(a.halted, 0);
  EXPECT_GT(a.time_loss_sum, 1.0);
  EXPECT_GT(a.last_loss.size(), 40u);  // respawned vehicles count too
  EXPECT_NEAR(a.time_loss_sum, b.time_loss_sum, 1e-6);
  EXPECT_EQ(a.halted, b.halted);
}

// SUMO's clock advances by the configured tick, and the densities are still held once a second.
TEST(SumoBackend, SumoStepsAsLongAsTheTick) {
  for (double dt : {0.05, 0.1}) {
    TrafficConfig c = Busy("libsumo");
    c.dt = dt;
    auto sim = MakeTrafficSim(kTown01, c);
    Route route = BuildRoute(sim->map(), kRouteEdges, "t");
    EgoState ego;
    const RouteWaypoint& w = route.waypoints[5];
    ego.pose = {w.position.x(), w.position.y(), w.yaw};
    sim->Reset(4, route, ego);
    EXPECT_DOUBLE_EQ(sim->SimSeconds(), 0.0);
    const int ticks = static_cast<int>(std::lround(12.0 / dt));  // 12 s
    int vehicles = 0, pedestrians = 0;
    for (int t = 0; t < ticks; ++t) {
      sim->SetEgo(ego, 5);
      sim->Step();
      EXPECT_NEAR(sim->SimSeconds(), (t + 1) * dt, 1e-9) << "dt " << dt << ", tick " << t + 1;
    }
    sim->Population(&vehicles, &pedestrians);
    EXPECT_GE(vehicles, 36) << "dt " << dt;  // 40 kept alive, a few may be waiting to enter
    EXPECT_GE(pedestrians, 36) << "dt " << dt;
  }
}

TEST(SumoBackend, SameSeedSameEpisodeDifferentSeedDifferent) {
  auto sim = MakeTrafficSim(kTown01, Busy("libsumo"));
  const EpisodeTrace a = RunEpisode(*sim, 11, 150, 4.0);
  const EpisodeTrace b = RunEpisode(*sim, 11, 150, 4.0);
  const EpisodeTrace c = RunEpisode(*sim, 12, 150, 4.0);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_NE(a.hash, c.hash);
}

TEST(SumoBackend, SecondLibsumoSimulationIsRefused) {
  auto first = MakeTrafficSim(kTown01, Busy("libsumo"));
  try {
    auto second = MakeTrafficSim(kTown01, Busy("libsumo"));
    FAIL() << "a second libsumo simulation was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("only one"), std::string::npos) << e.what();
  }
  first.reset();
  EXPECT_NO_THROW(MakeTrafficSim(kTown01, Busy("libsumo")));
}

TEST(SumoBackend, RouterFindsAConnectedRoute) {
  auto sim = MakeTrafficSim(kTown01, Busy("libsumo"));
  const auto edges = sim->FindRoute("A0B0", "A2A1");
  ASSERT_FALSE(edges.empty());
  EXPECT_EQ(edges.front(), "A0B0");
  EXPECT_EQ(edges.back(), "A2A1");
  EXPECT_NO_THROW(BuildRoute(sim->map(), edges, "found"));
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// The ego has a real route in SUMO, so SUMO's traffic brakes and queues behind it instead of
// driving through it.
TEST(SumoBackend, TrafficQueuesBehindAStandingEgo) {
  TrafficConfig c = Busy("libsumo");
  c.vehicles = 80;
  c.pedestrians = 0;
  auto sim = MakeTrafficSim(kTown01, c);
  const Route route = BuildRoute(sim->map(), {"B1B2", "B2C2"}, "q");
  EgoState ego;
  const auto& w = route.waypoints[60];
  ego.pose = {w.position.x(), w.position.y(), w.yaw};
  sim->Reset(4, route, ego);
  WorldState world;
  int overlaps = 0, queued = 0;
  for (int t = 0; t < 1200; ++t) {
    sim->SetEgo(ego, 60);
    sim->Step();
    sim->Read(world);
    for (const Actor& a : world.actors) {
      if (a.kind != ActorKind::Vehicle) continue;
      overlaps += BoxesOverlap(ego.Box(), a.Box());
      const Vec2 rel = ToFrame(ego.pose, a.center);
      if (rel.x() < -3 && rel.x() > -15 && std::abs(rel.y()) < 1.0 && a.speed < 0.2 &&
          std::abs(WrapAngle(a.yaw - ego.pose.yaw)) < 0.3)
        ++queued;
    }
  }
  EXPECT_EQ(overlaps, 0);
  EXPECT_GT(queued, 0) << "no car ever waited behind the ego";
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// Each libtraci backend has its own server and labelled connection: several can run side by
// side in one process (vectorised envs), each giving the episode it gives alone.
TEST(SumoBackend, TwoLibtraciSimulationsInOneProcessStayIndependent) {
  EpisodeTrace alone;
  {
    auto sim = MakeTrafficSim(kTown01, Busy("libtraci"));
    alone = RunEpisode(*sim, 8, 100, 4.0);
  }
  auto a = MakeTrafficSim(kTown01, Busy("libtraci"));
  auto b = MakeTrafficSim(kTown01, Busy("libtraci"));
  const EpisodeTrace other = RunEpisode(*b, 9, 50, 4.0);  // b starts first and stays open
  const EpisodeTrace first = RunEpisode(*a, 8, 100, 4.0);
  const EpisodeTrace other_again = RunEpisode(*b, 9, 50, 4.0);
  EXPECT_EQ(first.hash, alone.hash);
  EXPECT_EQ(other.hash, other_again.hash);
  EXPECT_NE(first.hash, other.hash);
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// The ego's contacts (tick, actor centre rounded to cm) over a kinematic replay that drives
// through the traffic, from every list the monitors see; `sensed` counts world.actors.
std::vector<std::string> Contacts(double sense_radius, int* sensed) {
  TrafficConfig c = Busy("libsumo");
  c.vehicles = 80;
  c.pedestrians = 20;
  c.sense_radius = sense_radius;
  auto sim = MakeTrafficSim(kTown01, c);
  const Route route = BuildRoute(sim->map(), kRouteEdges, "c");
  EgoState ego;
  auto place = [&](double s) {
    const auto& w = route.waypoints[std::min<std::size_t>(route.waypoints.size() - 1, static_cast<std::size_t>(s))];
    ego.pose = {w.position.x(), w.position.y(), w.yaw};
    ego.vx = 6;
  };
  place(5);
  sim->Reset(11, route, ego);
  WorldState world;
  std::vector<std::string> contacts;
  *sensed = 0;
  for (int t = 0; t < 900; ++t) {
    const double s = std::fmod(5 + 0.6 * t, route.length - 10);
    place(s);
    sim->SetEgo(ego, s);
    sim->Step();
    sim->Read(world);
    *sensed += static_cast<int>(world.actors.size());
    for (const std::vector<Actor>* list : {&world.actors, &world.contact_actors})
      for (const Actor& a : *list)
        if (BoxesOverlap(ego.Box(), a.Box()))
          contacts.push_back(std::to_string(t) + " " + std::to_string(std::lround(a.center.x() * 100)) + " " +
                             std::to_string(std::lround(a.center.y() * 100)));
  }
  return contacts;
}

// A 1 m sensing radius hides the traffic from the observation, not from the collision check:
// the monitors see the same contacts as with the default 60 m.
TEST(SumoBackend, SmallSenseRadiusStillSeesEveryContact) {
  int sensed_wide = 0, sensed_narrow = 0;
  const std::vector<std::string> wide = Contacts(60, &sensed_wide);
  const std::vector<std::string> narrow = Contacts(1, &sensed_narrow);
  ASSERT_FALSE(wide.empty()) << "the replay never touched an actor: the test scene is wrong";
  EXPECT_EQ(narrow, wide);
  EXPECT_LT(sensed_narrow * 20, sensed_wide) << "a 1 m radius should sense almost nothing";
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// A one-way street Z - A - T1 - T2 - B whose T1 and T2 are 0.3 m long (real nets have such
// edges: Bologna's 87[1][1] is 0.24 m), so the ego (4.6 m) spans five lanes when it enters B.
std::filesystem::path TinyEdgeNet() {
  const std::filesystem::path dir = sd_test::TestTempRootPath() / "tiny_edges";
  std::filesystem::create_directories(dir);
  const std::filesystem::path net =
      sd_test::Netconvert(dir, "tiny",
                          "<nodes>\n  <node id=\"n0\" x=\"-300\" y=\"0\"/>\n  <node id=\"n1\" x=\"-100\" y=\"0\"/>\n"
                          "  <node id=\"n2\" x=\"0\" y=\"0\"/>\n  <node id=\"n3\" x=\"0.3\" y=\"0\"/>\n"
                          "  <node id=\"n4\" x=\"0.6\" y=\"0\"/>\n  <node id=\"n5\" x=\"200\" y=\"0\"/>\n</nodes>\n",
                          "<edges>\n  <edge id=\"Z\" from=\"n0\" to=\"n1\" speed=\"13.89\"/>\n"
                          "  <edge id=\"A\" from=\"n1\" to=\"n2\" speed=\"13.89\"/>\n"
                          "  <edge id=\"T1\" from=\"n2\" to=\"n3\" speed=\"13.89\"/>\n"
                          "  <edge id=\"T2\" from=\"n3\" to=\"n4\" speed=\"13.89\"/>\n"
                          "  <edge id=\"B\" from=\"n4\" to=\"n5\" speed=\"13.89\"/>\n</edges>\n");
  return net;
}

// The ego driven slowly over the two 0.3 m edges with cars queued behind it, then standing:
// at every tick SUMO has it on a lane of its route (internal lanes included), at the place we
// put it, and never teleports it.
TEST(SumoBackend, EgoStaysOnItsRouteLanesOverEdgesShorterThanItself) {
  TrafficConfig c;
  c.vehicles = 4;  // they enter on Z (never on the ego's first edge) and queue behind the ego
  c.pedestrians = 0;
  auto sim = MakeTrafficSim(TinyEdgeNet().string(), c);
  const Route route = BuildRoute(sim->map(), {"A", "T1", "T2", "B"}, "tiny");
  int followers = 0;
  // 40 s at 2 m/s: the ego's centre from 60 m on A over T1, T2 to 12 m on B.
  sd_test::DriveScriptedEgo(*sim, route, 1, 60, 2.0, 400, 0, [&](const sd_test::ScriptedEgoTick& k) {
    const std::string edge = libsumo::Lane::getEdgeID(k.lane);
    EXPECT_TRUE(edge[0] == ':' || std::find(route.edges.begin(), route.edges.end(), edge) != route.edges.end())
        << "tick " << k.t << ": ego on " << k.lane;
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition("ego");
    EXPECT_LT(std::hypot(p.x - k.front.x(), p.y - k.front.y()), 0.5) << "tick " << k.t;
    for (const std::string& id : libsumo::Simulation::getStartingTeleportIDList()) EXPECT_NE(id, "ego");
    for (const Actor& a : k.world->actors)
      followers += a.kind == ActorKind::Vehicle && ToFrame(k.ego->pose, a.center).x() < 0;
  });
  EXPECT_GT(followers, 0) << "no car ever followed the ego";
}

}  // namespace
}  // namespace sd
