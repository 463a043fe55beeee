// A test's scripted ego: driven along its route at a fixed speed, as DrivingEnv would send it,
// with SUMO stepped and read each tick, and SUMO's own view of the ego checked after each.
#pragma once

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <functional>
#include <string>

#include "core/geometry.hpp"
#include "core/route.hpp"
#include "core/traffic_sim.hpp"
#include "core/world_state.hpp"

namespace sd_test {

struct ScriptedEgoTick {
  int t = 0;
  double s = 0;  // m, the ego's centre along the route
  const sd::EgoState* ego = nullptr;
  const sd::WorldState* world = nullptr;
  std::string lane;  // SUMO's lane of the ego (never empty: asserted)
  sd::Vec2 front;    // our ego's front bumper (SUMO's reference point)
};

// Resets `sim` with `seed` and the ego at `s0` m along `route` moving at `speed` m/s, then
// for up to `ticks` ticks of 0.1 s (and while the front stays `end_margin` m before the
// route's end) moves it speed x 0.1 m on, sends it, steps and reads SUMO, asserts SUMO has it
// on a lane and calls `check`. Returns early on that fatal failure.
inline void DriveScriptedEgo(sd::TrafficSim& sim, const sd::Route& route, int seed, double s0, double speed, int ticks,
                             double end_margin, const std::function<void(const ScriptedEgoTick&)>& check) {
  sd::Polyline line;
  for (const sd::RouteWaypoint& w : route.waypoints) line.push_back(w.position);
  sd::EgoState ego;
  ScriptedEgoTick k;
  k.s = s0;
  auto place = [&] {
    ego.pose = sd::PoseAtArcLength(line, k.s);
    ego.vx = speed;
  };
  place();
  sim.Reset(seed, route, ego);
  sd::WorldState world;
  k.ego = &ego;
  k.world = &world;
  for (k.t = 0; k.t < ticks && k.s + 0.5 * ego.length + end_margin < route.length; ++k.t) {
    k.s += 0.1 * speed;
    place();
    sim.SetEgo(ego, k.s);
    sim.Step();
    sim.Read(world);
    k.lane = libsumo::Vehicle::getLaneID("ego");
    ASSERT_FALSE(k.lane.empty()) << "tick " << k.t << ": SUMO has the ego on no lane";
    k.front = ego.pose.position() + ego.pose.forward() * (0.5 * ego.length);
    check(k);
  }
}

}  // namespace sd_test
