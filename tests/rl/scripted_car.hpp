// A test's traffic: SUMO (the town, its signals, no background traffic unless configured)
// plus one scripted car that ignores the ego, as a SUMO car with the right of way does: it
// appears once the ego's front reaches a route s, drives along given lanes at a given speed
// (braking to a turning speed) and, if told so, follows the ego once the ego is wholly past a
// route s (2 m behind its rear). The autopilot sees it as any other vehicle (lane and lane s
// included, for its predictions); the monitors count contacts with it.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/traffic_sim.hpp"
#include "rl/driving_env.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd::test {

struct ScriptedCarSpec {
  std::vector<std::string> lanes;  // SUMO lane ids the car drives along, in order
  double before_end = 0;           // m: its front starts this far before the end of lanes[0]
  double speed = 0;                // m/s at the start
  double decel = 0;                // m/s^2 of braking down to turn_speed (0: none)
  double turn_speed = 0;           // m/s
  std::string ego_lane;            // the appearance is counted from the first route waypoint on it
  double trigger = 0;              // m before that waypoint the ego's front makes the car appear
  bool follows = false;            // follows the ego once the ego is wholly past that waypoint
};

class ScriptedCar final : public TrafficSim {
 public:
  ScriptedCar(const EnvConfig& c, ScriptedCarSpec spec)
      : sumo_(MakeTrafficSim(c.net_file, c.traffic)), spec_(std::move(spec)) {
    const RoadMap& m = sumo_->map();
    for (const std::string& id : spec_.lanes) {
      const auto it = std::find_if(m.lanes.begin(), m.lanes.end(), [&](const Lane& l) { return l.id == id; });
      lanes_.push_back(static_cast<int>(it - m.lanes.begin()));
      starts_.push_back(PolylineLength(line_));
      for (const Vec2& p : it->shape)
        if (line_.empty() || (p - line_.back()).norm() > 1e-6) line_.push_back(p);
    }
    starts_.push_back(PolylineLength(line_));
  }
  const RoadMap& map() const override { return sumo_->map(); }
  std::shared_ptr<const TownModel> town() const override { return sumo_->town(); }
  const char* backend_name() const override { return "libsumo + a scripted car"; }
  void Reset(std::uint64_t seed, const Route& route, const EgoState& ego) override {
    sumo_->Reset(seed, route, ego);
    mark_s_ = -1;
    for (const RouteWaypoint& w : route.waypoints)
      if (mark_s_ < 0 && map().lanes[w.lane].id == spec_.ego_lane) mark_s_ = w.s;
    front_ = -1;
  }
  void SetEgo(const EgoState& ego, double route_s) override {
    sumo_->SetEgo(ego, route_s);
    ego_ = ego;
    ego_front_s_ = route_s + 0.5 * ego.length;
  }
  void Step() override {
    sumo_->Step();
    if (front_ < 0 && ego_front_s_ >= mark_s_ - spec_.trigger)
      front_ = starts_[1] - spec_.before_end, speed_ = spec_.speed;
    if (front_ < 0) return;
    double to = front_ + 0.1 * std::max(spec_.turn_speed, speed_ - 0.1 * spec_.decel);
    if (spec_.follows && ego_front_s_ - ego_.length > mark_s_) {
      const Vec2 rear = ego_.pose.position() - ego_.pose.forward() * (0.5 * ego_.length);
      to = std::min(to, ProjectOntoPolyline(line_, rear).s - 2.0);
    }
    to = std::min(to, starts_.back());
    speed_ = std::max(0.0, to - front_) / 0.1;
    front_ = std::max(front_, to);
  }
  double SimSeconds() override { return sumo_->SimSeconds(); }
  void Read(WorldState& world) override {
    sumo_->Read(world);
    if (front_ >= 0) world.actors.push_back(Car());
  }
  void SetPopulation(int vehicles, int pedestrians) override { sumo_->SetPopulation(vehicles, pedestrians); }
  void Population(int* vehicles, int* pedestrians) override { sumo_->Population(vehicles, pedestrians); }
  std::vector<std::string> FindRoute(const std::string& from, const std::string& to) override {
    return sumo_->FindRoute(from, to);
  }
  bool on_the_road() const { return front_ >= 0; }
  double mark_s() const { return mark_s_; }  // route s of the ego's first waypoint on spec.ego_lane
  Actor Car() const {
    Actor a;
    a.uid = 100000;
    a.id = "scripted";
    const Vec2 front = PoseAtArcLength(line_, front_).position(),
               rear = PoseAtArcLength(line_, front_ - 4.5).position();
    a.center = 0.5 * (front + rear);
    a.yaw = std::atan2(front.y() - rear.y(), front.x() - rear.x());
    a.speed = speed_;
    int k = 0;
    while (k + 1 < static_cast<int>(lanes_.size()) && front_ >= starts_[k + 1]) ++k;
    a.lane = lanes_[k];
    a.lane_s = (front_ - starts_[k]) * map().lanes[a.lane].length / (starts_[k + 1] - starts_[k]);
    return a;
  }

 private:
  std::unique_ptr<TrafficSim> sumo_;
  ScriptedCarSpec spec_;
  std::vector<int> lanes_;      // map lane of each of spec.lanes
  std::vector<double> starts_;  // m along line_ where each begins (and the end)
  Polyline line_;               // the car's path (lane shapes joined)
  double mark_s_ = -1, ego_front_s_ = 0;
  EgoState ego_;
  double front_ = -1, speed_ = 0;  // the car's front along line_ (m; -1 not yet there), m/s
};

}  // namespace sd::test
