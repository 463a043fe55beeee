// SumoBackend<Api>: the one implementation of TrafficSim over SUMO's C++ API, shared by
// libsumo (in process) and libtraci (TCP): `Api` names the namespace's classes and how to
// start and stop a simulation. Included only by libsumo_sim.cpp and traci_sim.cpp, which
// each include one of SUMO's two headers (they cannot share a translation unit).
//
// Tick phases (called by the env in this order): SetEgo (moveTo where SUMO has the ego, then
// moveToXY + setSpeed: RefreshEgoLanes says why; near lanes shorter than a tick's travel only
// the speed, and SUMO moves the ego: short_lane_zones.hpp), Step (SUMO's simulationStep,
// background respawn near the route: spawn_area.hpp), Read (context subscription around the
// ego, signal states by subscription, and once a second every background vehicle's speed, time
// loss and lane: WorldState::background, by getters with libsumo, by the variable subscription
// each vehicle gets when it is added with libtraci). Reset loads the episode's net: the whole
// one, or on a city-sized net the route's corridor cut by netconvert (net_crop.hpp), where
// FindRoute routes on our map (map_router.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/config_error.hpp"
#include "sumo_bridge/ego_vehicle_type.hpp"
#include "sumo_bridge/map_router.hpp"
#include "sumo_bridge/net_crop.hpp"
#include "sumo_bridge/population_limit.hpp"
#include "sumo_bridge/route_samples.hpp"
#include "sumo_bridge/short_lane_zones.hpp"
#include "sumo_bridge/signal_programmes.hpp"
#include "sumo_bridge/spawn_area.hpp"
#include "sumo_bridge/sumo_args.hpp"
#include "sumo_bridge/town_loader.hpp"

namespace sd {

template <class Api>
class SumoBackend final : public TrafficSim {
 public:
  SumoBackend(const std::string& net_file, const TrafficConfig& config)
      : net_file_(net_file),
        config_(config),
        town_(LoadTown(net_file)),
        map_(town_->map),
        cropper_(map_, net_file, config) {
    CheckPopulation(map_, net_file_, config_.vehicles, config_.pedestrians);
    for (std::size_t e = 0; e < map_.edges.size(); ++e) {
      const Edge& edge = map_.edges[e];
      if (edge.kind != EdgeKind::Normal) continue;
      bool car = false, walk = false;
      for (int l : edge.lanes) {
        car = car || map_.lanes[l].drivable;
        walk = walk || (map_.lanes[l].pedestrian && !map_.lanes[l].drivable);
      }
      if (car && edge.length > 10) car_edges_.push_back(static_cast<int>(e));
      if (walk && edge.length > 10) walk_edges_.push_back(static_cast<int>(e));
    }
    const std::string tag = std::to_string(reinterpret_cast<std::uintptr_t>(this));
    tag_ = tag;
    additional_ = WriteSignalProgrammes(map_, config_, tag);
    ego_type_file_ = WriteEgoVehicleType(tag);
    crop_.file = net_file_;
  }

  ~SumoBackend() override {
    Api::Stop(conn_);
    for (const std::string& ours : {additional_, crop_additional_, ego_type_file_}) {  // our temporary files
      if (ours.empty()) continue;
      std::error_code ec;
      const std::filesystem::path file(ours);
      std::filesystem::remove(file, ec);
      std::filesystem::remove(file.parent_path(), ec);  // only if empty
    }
  }

  const RoadMap& map() const override { return map_; }
  std::shared_ptr<const TownModel> town() const override { return town_; }
  const char* backend_name() const override { return Api::kName; }

  // Each call runs through Guarded: with libtraci a server that died becomes a RuntimeFailure
  // saying how (TraciApi::Guard); libsumo runs it as is.
  void Reset(std::uint64_t seed, const Route& route, const EgoState& ego) override {
    Guarded([&] { DoReset(seed, route, ego); });
  }
  void SetEgo(const EgoState& ego, double route_s) override {
    Guarded([&] { DoSetEgo(ego, route_s); });
  }
  void Step() override {
    Guarded([&] { DoStep(); });
  }
  void Read(WorldState& world) override {
    Guarded([&] { DoRead(world); });
  }
  double SimSeconds() override {
    return Guarded([&] {
      Api::Activate(conn_);
      return Api::Simulation::getTime() - reset_time_;
    });
  }

  void DoReset(std::uint64_t seed, const Route& route, const EgoState& ego) {
    rng_.seed(seed);
    uid_.clear();
    background_uid_.clear();
    sizes_.clear();
    types_.clear();
    next_uid_ = 0;
    spawned_ = 0;
    route_ = &route;
    zones_ = ShortLaneZones(map_, route, ego.length);
    in_zone_ = false;
    ego_lane_.clear();  // not on the road until the first step
    car_pool_ = EdgesNearRoute(map_, car_edges_, route, config_.spawn_radius);
    walk_pool_ = EdgesNearRoute(map_, walk_edges_, route, config_.spawn_radius);
    UseEpisodeNet(route);
    const std::vector<std::string> args = SumoArgs(crop_.file, config_, seed, OurAdditionalFiles());
    if (!conn_.running) {
      Api::Start(args, conn_);
    } else {
      Api::Activate(conn_);
      Api::Simulation::load(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (config_.signal_mode == "off") {
      if (crop_.whole)
        for (const TrafficLight& tl : map_.traffic_lights) Api::TrafficLight::setProgram(tl.id, "off");
      else  // the cut net's lights, those its border changed included
        for (const std::string& id : Api::TrafficLight::getIDList()) Api::TrafficLight::setProgram(id, "off");
    }

    // The ego: a real vehicle with the planned route, moved by us every tick, never teleported
    // (its type's base: ego_vehicle_type.hpp).
    Api::Route::add("sd_ego_route", route.edges);
    Api::VehicleType::copy(kEgoBaseType, "sd_ego_type");
    Api::VehicleType::setLength("sd_ego_type", ego.length);
    Api::VehicleType::setWidth("sd_ego_type", ego.width);
    Api::VehicleType::setMinGap("sd_ego_type", config_.ego_min_gap);
    const Lane& first = map_.lanes[route.waypoints.front().lane];
    Api::Vehicle::add(kEgo, "sd_ego_route", "sd_ego_type", "now", std::to_string(first.index_in_edge), "0", "0",
                      "current", "max");
    Api::Vehicle::setSpeedMode(kEgo, 0);
    Api::Vehicle::setLaneChangeMode(kEgo, 0);

    for (int i = 0; i < config_.vehicles; ++i) SpawnVehicle(true);
    first_walker_.clear();
    for (int i = 0; i < config_.pedestrians; ++i) SpawnPedestrian();
    // The ego's arc length along its route (it may start some way in): the nearest waypoint.
    double s0 = 0, best = 1e18;
    for (const RouteWaypoint& w : route.waypoints) {
      const double d = (w.position - ego.pose.position()).squaredNorm();
      if (d < best) best = d, s0 = w.s - 0.5 * ego.length;
    }
    DoSetEgo(ego, std::max(0.0, s0));
    last_front_s_ = s0 + ego.length;  // the nearest waypoint is the centre's
    Api::Simulation::step();
    BuildPedestrianRouter();

    const std::vector<int> veh_vars = {libsumo::VAR_POSITION, libsumo::VAR_ANGLE,       libsumo::VAR_LENGTH,
                                       libsumo::VAR_WIDTH,    libsumo::VAR_SPEED,       libsumo::VAR_SIGNALS,
                                       libsumo::VAR_LANE_ID,  libsumo::VAR_LANEPOSITION};
    const std::vector<int> ped_vars = {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_LENGTH,
                                       libsumo::VAR_WIDTH, libsumo::VAR_SPEED};
    read_radius_ = std::max(config_.sense_radius, ContactReach(ego));
    Api::Vehicle::subscribeContext(kEgo, libsumo::CMD_GET_VEHICLE_VARIABLE, read_radius_, veh_vars);
    Api::Vehicle::subscribeContext(kEgo, libsumo::CMD_GET_PERSON_VARIABLE, read_radius_, ped_vars);
    PickSignalsToRead(route);
    for (int t : read_tls_)
      Api::TrafficLight::subscribe(map_.traffic_lights[t].id, {libsumo::TL_RED_YELLOW_GREEN_STATE});
    tick_ = 0;
    respawn_every_ = std::max<std::int64_t>(1, std::llround(1.0 / config_.dt));
    reset_time_ = Api::Simulation::getTime();
  }

  void DoSetEgo(const EgoState& ego, double route_s) {
    Api::Activate(conn_);
    const Vec2 front = ego.pose.position() + ego.pose.forward() * (0.5 * ego.length);
    ego_front_ = front;
    // SUMO may lag ours by a tick or two: it keeps driving until its own ego is wholly on its lane.
    const bool sumo_back_on_lane = ego_lane_pos_ >= ego.length + 1.0;
    if (!sumo_back_on_lane && ego.vx > kRefreshMinSpeed) RefreshEgoLanes();
    const double front_s = route_s + 0.5 * ego.length, advance = front_s - last_front_s_;
    last_front_s_ = front_s;
    if (!ego_lane_.empty() && (InShortLaneZone(zones_, front_s) || (in_zone_ && !sumo_back_on_lane))) {
      in_zone_ = true;
      DriveEgoThroughZone(advance);
      return;
    }
    in_zone_ = false;
    // The route's edge under the ego's front is a hint (the route may pass a place twice); the
    // lane is SUMO's choice from x, y (laneIndex -1): a lane hint wins over x, y in SUMO 1.15
    // (eclipse-sumo/sumo#6870), so in a blended lane change SUMO would put the ego on the route's
    // exit lane while it still drives on the entry lane, a lane width or more away.
    std::string edge;
    if (route_ && !route_->waypoints.empty()) {
      const Lane& l = map_.lanes[WaypointAt(route_s + 0.5 * ego.length).lane];
      if (!l.internal) edge = map_.edges[l.edge].id;
    }
    try {
      Api::Vehicle::moveToXY(kEgo, edge, -1, front.x(), front.y(), YawToSumoAngle(ego.pose.yaw), 1);
      Api::Vehicle::setSpeed(kEgo, std::max(0.0, ego.vx));
    } catch (const libsumo::TraCIException&) {
      // The ego left SUMO (arrived at its route end); the episode is about to end.
    }
  }

  // Near a lane shorter than a tick's travel (short_lane_zones.hpp) SUMO moves the ego itself,
  // along its route by the distance ours moved this tick (m; speed mode 0: exactly speed x dt).
  void DriveEgoThroughZone(double advance) {
    try {
      Api::Vehicle::setSpeed(kEgo, std::max(0.0, advance) / config_.dt);
    } catch (const libsumo::TraCIException&) {
      // The ego left SUMO (arrived at its route end); the episode is about to end.
    }
  }

  // SUMO keeps the lanes a vehicle's back still covers (its "further lanes", each of which
  // counts the vehicle as a partial occupant) and a follower on one of them asks for the
  // vehicle's back there. For the moved ego that list can go stale: while the ego stays on
  // one lane, moveToXY only sets its position (MSVehicle::Influencer::postProcessRemoteControl,
  // keepLane), so behind a chain of lanes shorter than the ego (Bologna's 0.24 m edges and
  // short internal lanes) a lane it has left may still hold it. SUMO then warns `Request
  // backPos of vehicle 'ego' for invalid lane` and aborts in MSVehicle::getBackPositionOnLane
  // (bologna_acosta_peds, random_routes seed 5, --seeds 0, route 6 at t = 107 s, every time).
  // So before moveToXY, while the ego's back may reach behind its lane (SUMO's lane position of
  // its front under its length + 1 m), the ego is put back where SUMO has it (moveTo: off its
  // lane and on again at the same lane and position), which rebuilds that list from the ego's
  // length; with it that episode drives to the end. Only then, and only while the ego moves
  // faster than kRefreshMinSpeed (standing or creeping it leaves no lane behind): refreshed
  // every tick, SUMO's cars behind a standing or creeping ego drove into it as if it were not
  // there (12 of 20 autopilot collisions over the README's seven autopilot configs, against 1
  // without the refresh; refreshed only while its back may reach behind its lane, demo
  // town01_test_03 seed 0 kept its collision at 0.39 m/s on a crossing).
  // The same abort on 87[1][1]_1 inside one simulationStep (route 7, seed 1 of
  // real_bologna.yaml) came from moveToXY re-inserting the ego beyond that 0.24 m lane: around
  // such lanes SUMO drives the ego itself (short_lane_zones.hpp, DriveEgoThroughZone).
  static constexpr double kRefreshMinSpeed = 1.0;  // m/s
  void RefreshEgoLanes() {
    if (ego_lane_.empty()) return;
    try {
      Api::Vehicle::moveTo(kEgo, ego_lane_, ego_lane_pos_);
    } catch (const libsumo::TraCIException&) {
      // Not on the road (arrived); moveToXY below tells the same.
    }
  }

  void DoStep() {
    Api::Activate(conn_);
    Api::Simulation::step();
    ++tick_;
    if (tick_ % respawn_every_ == 0) {  // hold the densities once a second
      const int vehicles = Api::Vehicle::getIDCount() - 1;
      for (int i = vehicles; i < config_.vehicles; ++i) SpawnVehicle(false);
      const int persons = Api::Person::getIDCount();
      for (int i = persons; i < config_.pedestrians; ++i) SpawnPedestrian();
    }
  }

  void DoRead(WorldState& world) {
    Api::Activate(conn_);
    world.actors.clear();
    world.contact_actors.clear();
    ReadContext(Api::Vehicle::getContextSubscriptionResults(kEgo), world);
    world.background.clear();  // sampled once a second (every respawn_every_ ticks), else empty
    if (tick_ % respawn_every_ == 0) {
      if constexpr (Api::kDirectReads)
        ReadBackgroundDirect(world);
      else
        ReadBackground(Api::Vehicle::getAllSubscriptionResults(), world);
    }
    world.stop_lines.assign(map_.stop_lines.size(), SignalState::None);
    const libsumo::SubscriptionResults tls = Api::TrafficLight::getAllSubscriptionResults();
    tls_state_.resize(map_.traffic_lights.size());
    for (int t : read_tls_) {
      auto it = tls.find(map_.traffic_lights[t].id);
      if (it == tls.end()) continue;
      auto v = it->second.find(libsumo::TL_RED_YELLOW_GREEN_STATE);
      if (v != it->second.end()) tls_state_[t] = v->second->getString();
    }
    for (int i : read_stop_lines_) {
      const StopLine& sl = map_.stop_lines[i];
      if (sl.tls < 0) continue;
      const std::string& s = tls_state_[sl.tls];
      if (sl.link_index >= 0 && sl.link_index < static_cast<int>(s.size()))
        world.stop_lines[i] = SumoSignalChar(s[sl.link_index]);
    }
  }

  void SetPopulation(int vehicles, int pedestrians) override {
    CheckPopulation(map_, net_file_, vehicles, pedestrians);
    config_.vehicles = vehicles;
    config_.pedestrians = pedestrians;
  }

  void Population(int* vehicles, int* pedestrians) override {
    Guarded([&] {
      Api::Activate(conn_);
      *vehicles = Api::Vehicle::getIDCount() - 1;  // without the ego
      *pedestrians = Api::Person::getIDCount();
    });
  }

  std::vector<std::string> FindRoute(const std::string& from, const std::string& to) override {
    if (cropper_.crops()) {  // SUMO holds at most a cut net: never load the whole one to route
      if (!router_) router_ = std::make_unique<MapRouter>(map_);
      return router_->Route(from, to);
    }
    return Guarded([&]() -> std::vector<std::string> {
      EnsureRunning();
      try {
        return Api::Simulation::findRoute(from, to, "DEFAULT_VEHTYPE").edges;
      } catch (const libsumo::TraCIException&) {
        return {};
      }
    });
  }

 private:
  static constexpr const char* kEgo = "ego";

  template <class Fn>
  auto Guarded(Fn&& fn) -> decltype(fn()) {
    if constexpr (requires { Api::Guard(conn_, fn); })
      return Api::Guard(conn_, std::forward<Fn>(fn));
    else
      return fn();
  }
  static constexpr int kBrakeLightBit = 1 << 3;  // SUMO VEH_SIGNAL_BRAKELIGHT

  // Our additional files, comma-separated: the ego's type, then the signal programmes (if any;
  // on a cut net only the lights it holds as the whole net has them).
  std::string OurAdditionalFiles() const {
    const std::string& programmes = crop_.whole ? additional_ : crop_additional_;
    return programmes.empty() ? ego_type_file_ : ego_type_file_ + "," + programmes;
  }

  // This episode's net (net_crop.hpp): on a cut one the spawn pools keep only its edges, and
  // the signal programmes only its lights that are as in the whole net.
  void UseEpisodeNet(const Route& route) {
    crop_ = cropper_.For(route);
    if (crop_.whole) return;
    for (std::vector<int>* pool : {&car_pool_, &walk_pool_})
      pool->erase(std::remove_if(pool->begin(), pool->end(), [&](int e) { return !crop_.has_edge[e]; }), pool->end());
    if (!additional_.empty())
      crop_additional_ = WriteSignalProgrammes(map_, config_, tag_ + "_crop", &crop_.same_light);
  }

  void EnsureRunning() {
    if (conn_.running) {
      Api::Activate(conn_);
      return;
    }
    Api::Start(SumoArgs(net_file_, config_, 0, OurAdditionalFiles()), conn_);
  }

  // m between SUMO positions (front bumpers) within which an actor may have its centre within
  // kContactCentreDistance of the ego's: the monitors read this far whatever sense_radius is.
  double ContactReach(const EgoState& ego) {
    const double longest =
        std::max(Api::VehicleType::getLength("DEFAULT_VEHTYPE"), Api::VehicleType::getLength("DEFAULT_PEDTYPE"));
    return kContactCentreDistance + 0.5 * ego.length + 0.5 * longest + 1.0;  // + 1 m margin
  }

  // The last route waypoint at or before arc length `s` (m), the first one before the route.
  const RouteWaypoint& WaypointAt(double s) const {
    const auto& wps = route_->waypoints;
    auto it = std::upper_bound(wps.begin(), wps.end(), s, [](double v, const RouteWaypoint& w) { return v < w.s; });
    return it == wps.begin() ? wps.front() : *(it - 1);
  }

  int Uid(const std::string& id) {
    auto [it, inserted] = uid_.try_emplace(id, next_uid_);
    if (inserted) ++next_uid_;
    return it->second;
  }

  void ReadContext(const libsumo::SubscriptionResults& results, WorldState& world) {
    ego_lane_.clear();
    for (const auto& [id, vars] : results) {
      if (id == kEgo) {
        ReadEgoLane(vars);
        continue;
      }
      Actor a;
      // Persons and vehicles share one result map; only vehicles carry a lane (a scenario's
      // persons have ids of their own, ours the "sd_p" prefix).
      const bool walker = id.rfind("sd_p", 0) == 0 || !vars.count(libsumo::VAR_LANE_ID);
      a.kind = walker ? ActorKind::Pedestrian : ActorKind::Vehicle;
      auto get = [&](int var) -> const libsumo::TraCIResult* {
        auto it = vars.find(var);
        return it == vars.end() ? nullptr : it->second.get();
      };
      const auto* pos = dynamic_cast<const libsumo::TraCIPosition*>(get(libsumo::VAR_POSITION));
      const auto* ang = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_ANGLE));
      if (!pos || !ang) continue;
      a.uid = Uid(id);
      // Sizes never change: ask once per actor (libsumo's person subscriptions omit them).
      if (static_cast<int>(sizes_.size()) <= a.uid) sizes_.resize(a.uid + 1, {-1.0, -1.0});
      auto& size = sizes_[a.uid];
      if (size.first < 0) {
        const auto* len = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_LENGTH));
        const auto* wid = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_WIDTH));
        const bool person = a.kind == ActorKind::Pedestrian;
        size.first = len ? len->value : person ? Api::Person::getLength(id) : Api::Vehicle::getLength(id);
        size.second = wid ? wid->value : person ? Api::Person::getWidth(id) : Api::Vehicle::getWidth(id);
      }
      a.length = size.first;
      a.width = size.second;
      a.id = id;
      a.type = TypeOf(a.uid, id, a.kind);
      if (const auto* spd = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_SPEED))) a.speed = spd->value;
      if (const auto* sig = dynamic_cast<const libsumo::TraCIInt*>(get(libsumo::VAR_SIGNALS)))
        a.braking = (sig->value & kBrakeLightBit) != 0;
      if (const auto* lane = dynamic_cast<const libsumo::TraCIString*>(get(libsumo::VAR_LANE_ID))) {
        a.lane = map_.FindLane(lane->value);
        if (const auto* ls = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_LANEPOSITION)))
          a.lane_s = ls->value;
      }
      a.yaw = SumoAngleToYaw(ang->value);
      const Vec2 front(pos->x, pos->y);
      // SUMO positions are the front bumper's (vehicles and persons alike).
      a.center = front - Vec2(std::cos(a.yaw), std::sin(a.yaw)) * (0.5 * a.length);
      // Read beyond sense_radius only for the monitors (SUMO measures between positions).
      const bool sensed = read_radius_ <= config_.sense_radius || (front - ego_front_).norm() <= config_.sense_radius;
      (sensed ? world.actors : world.contact_actors).push_back(a);
    }
  }

  // SUMO's vType id of actor `uid` (SUMO id `id`), asked once per actor: types never change.
  const std::string& TypeOf(int uid, const std::string& id, ActorKind kind) {
    if (static_cast<int>(types_.size()) <= uid) types_.resize(uid + 1);
    std::string& type = types_[uid];
    if (type.empty()) type = kind == ActorKind::Pedestrian ? Api::Person::getTypeID(id) : Api::Vehicle::getTypeID(id);
    return type;
  }

  // Where SUMO has the ego (its context subscription holds it too): lane id and front position.
  void ReadEgoLane(const libsumo::TraCIResults& vars) {
    const auto lane = vars.find(libsumo::VAR_LANE_ID), pos = vars.find(libsumo::VAR_LANEPOSITION);
    if (lane == vars.end() || pos == vars.end()) return;
    const auto* l = dynamic_cast<const libsumo::TraCIString*>(lane->second.get());
    const auto* p = dynamic_cast<const libsumo::TraCIDouble*>(pos->second.get());
    if (!l || !p || l->value.empty()) return;
    ego_lane_ = l->value;
    ego_lane_pos_ = p->value;
  }

  // Every background vehicle on the road (its variable subscription: SubscribeBackground).
  void ReadBackground(const libsumo::SubscriptionResults& results, WorldState& world) {
    for (const auto& [id, vars] : results) {
      if (id == kEgo) continue;
      BackgroundVehicle v;
      v.speed = -1;
      for (const auto& [var, value] : vars) {
        if (const auto* d = dynamic_cast<const libsumo::TraCIDouble*>(value.get()))
          (var == libsumo::VAR_SPEED ? v.speed : v.time_loss) = d->value;
        else if (const auto* lane = dynamic_cast<const libsumo::TraCIString*>(value.get()))
          v.lane = lane->value.empty() ? -1 : map_.FindLane(lane->value);
      }
      if (v.lane < 0 || v.speed < 0) continue;  // not on the road (yet)
      v.uid = BackgroundUid(id);
      world.background.push_back(v);
    }
  }

  // The same by getters (Api::kDirectReads): every vehicle SUMO has on the road.
  void ReadBackgroundDirect(WorldState& world) {
    for (const std::string& id : Api::Vehicle::getIDList()) {
      if (id == kEgo) continue;
      BackgroundVehicle v;
      v.lane = map_.FindLane(Api::Vehicle::getLaneID(id));
      if (v.lane < 0) continue;
      v.speed = Api::Vehicle::getSpeed(id);
      v.time_loss = Api::Vehicle::getTimeLoss(id);
      v.uid = BackgroundUid(id);
      world.background.push_back(v);
    }
  }

  // Background uids are their own (an Actor's uid stays as the context subscription meets it).
  int BackgroundUid(const std::string& id) {
    auto [it, inserted] = background_uid_.try_emplace(id, static_cast<int>(background_uid_.size()));
    return it->second;
  }

  void SubscribeBackground(const std::string& id) {
    if constexpr (Api::kDirectReads) return;
    try {
      Api::Vehicle::subscribe(id, {libsumo::VAR_SPEED, libsumo::VAR_TIMELOSS, libsumo::VAR_LANE_ID});
    } catch (const libsumo::TraCIException&) {
      // Not known to SUMO: it is not in WorldState::background.
    }
  }

  // The lights read every tick this episode: those with a stop line within kSignalReadRadius
  // of the route (every light when the route is empty). The others' stop lines stay None, so
  // the per-tick read follows the route, not the number of lights in the net.
  void PickSignalsToRead(const Route& route) {
    read_tls_.clear();
    read_stop_lines_.clear();
    const std::vector<Vec2> samples = RouteSamples(route);
    std::vector<bool> read(map_.traffic_lights.size(), samples.empty());
    if (!samples.empty()) {
      const double r = kSignalReadRadius;
      const Bounds b = Grown(Bounds::Of(samples), r);
      for (const StopLine& sl : map_.stop_lines) {
        if (sl.tls < 0 || read[sl.tls] || !b.Contains(sl.center())) continue;
        read[sl.tls] = std::any_of(samples.begin(), samples.end(),
                                   [&](const Vec2& p) { return (p - sl.center()).squaredNorm() <= r * r; });
      }
    }
    if (!crop_.whole)  // a light the cut changed has other links: its stop lines stay None
      for (std::size_t t = 0; t < read.size(); ++t) read[t] = read[t] && crop_.same_light[t];
    for (int t = 0; t < static_cast<int>(read.size()); ++t)
      if (read[t]) read_tls_.push_back(t);
    for (int i = 0; i < static_cast<int>(map_.stop_lines.size()); ++i)
      if (map_.stop_lines[i].tls >= 0 && read[map_.stop_lines[i].tls]) read_stop_lines_.push_back(i);
  }

  // SUMO builds its pedestrian router, a graph of the whole net (about 1 s on the 15 x 11 km
  // grid of scripts/make_large_net), the first time a walker enters a walking area: inside some
  // tick of the episode. Rerouting the episode's first walker once it walks (after Reset's step)
  // builds it in Reset instead, where the net is loaded; the walk it returns is the shortest one
  // the walker already has (GoldenEpisode.* and the backend's town01 hashes are unchanged).
  void BuildPedestrianRouter() {
    if (first_walker_.empty()) return;
    try {
      if (Api::Person::getStage(first_walker_, 0).type != libsumo::STAGE_WALKING) return;
      Api::Person::rerouteTraveltime(first_walker_);
    } catch (const libsumo::TraCIException&) {
      // Not walking (yet): the router is then built when a walker first needs it.
    }
  }

  int PickEdge(const std::vector<int>& pool) {
    std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
    return pool[pick(rng_)];
  }

  void SpawnVehicle(bool initial) {
    if (car_pool_.size() < 2) return;
    for (int attempt = 0; attempt < 10; ++attempt) {
      const int from = PickEdge(car_pool_), to = PickEdge(car_pool_);
      if (from == to) continue;
      // Never insert a car on the ego's first edge: it could appear inside or just behind the ego.
      if (route_ && !route_->edge_indices.empty() && from == route_->edge_indices.front()) continue;
      std::vector<std::string> edges;
      try {
        edges = Api::Simulation::findRoute(map_.edges[from].id, map_.edges[to].id, "DEFAULT_VEHTYPE").edges;
      } catch (const libsumo::TraCIException&) {
        continue;
      }
      double length = 0;
      for (const std::string& e : edges) length += map_.edges[map_.FindEdge(e)].length;
      if (edges.empty() || length < config_.vehicle_min_trip) continue;
      const bool runner = config_.red_light_runners > 0 && std::bernoulli_distribution(config_.red_light_runners)(rng_);
      const std::string id = "sd_v" + std::to_string(spawned_++);
      try {
        Api::Route::add(id + "_r", edges);
        Api::Vehicle::add(id, id + "_r", runner ? kRedRunnerType : "DEFAULT_VEHTYPE", "now", "best",
                          initial ? "random_free" : "base", "max");
      } catch (const libsumo::TraCIException&) {
        continue;
      }
      SubscribeBackground(id);
      return;
    }
  }

  void SpawnPedestrian() {
    if (walk_pool_.size() < 2) return;
    for (int attempt = 0; attempt < 10; ++attempt) {
      const int from = PickEdge(walk_pool_), to = PickEdge(walk_pool_);
      if (from == to) continue;
      std::vector<libsumo::TraCIStage> stages;
      try {
        stages = Api::Simulation::findIntermodalRoute(map_.edges[from].id, map_.edges[to].id, "", -1.0, 0, -1.0, -1.0,
                                                      0.0, libsumo::INVALID_DOUBLE_VALUE, 0.0, "DEFAULT_PEDTYPE");
      } catch (const libsumo::TraCIException&) {
        continue;
      }
      if (stages.empty() || stages.front().edges.empty()) continue;
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const std::string id = "sd_p" + std::to_string(spawned_++);
      try {
        Api::Person::add(id, map_.edges[from].id, u(rng_) * map_.edges[from].length * 0.9);
        for (const auto& st : stages) Api::Person::appendStage(id, st);
        if (first_walker_.empty()) first_walker_ = id;
      } catch (const libsumo::TraCIException&) {
        try {
          Api::Person::remove(id);
        } catch (const libsumo::TraCIException&) {
        }
        continue;
      }
      return;
    }
  }

  std::string net_file_;
  TrafficConfig config_;
  std::shared_ptr<const TownModel> town_;    // shared with every env on this net
  const RoadMap& map_;                       // town_->map
  std::string additional_;                   // our signal programmes ("" none)
  std::string ego_type_file_;                // the ego's vehicle type (ego_vehicle_type.hpp)
  std::string tag_;                          // this backend's temp file tag
  NetCropper cropper_;                       // traffic.net_crop (net_crop.hpp)
  NetCrop crop_;                             // the net SUMO has this episode
  std::string crop_additional_;              // our signal programmes for a cut net ("" none)
  std::unique_ptr<MapRouter> router_;        // FindRoute while nets are cut (made on first use)
  std::vector<int> car_edges_, walk_edges_;  // every edge a car (a pedestrian) may start or end on
  std::vector<int> car_pool_, walk_pool_;    // those within spawn_radius of this episode's route
  // m around the route whose lights are read: beyond the BEV's light distance and the cameras'
  // draw distance at `high` (200 m), so nothing the ego senses shows a light as None.
  static constexpr double kSignalReadRadius = 250.0;
  std::vector<int> read_tls_, read_stop_lines_;  // this episode's (PickSignalsToRead)
  std::string first_walker_;                     // this episode's first pedestrian ("" none yet)
  std::mt19937_64 rng_;
  std::unordered_map<std::string, int> uid_;
  std::unordered_map<std::string, int> background_uid_;  // WorldState::background uids
  int next_uid_ = 0;
  long spawned_ = 0;
  std::int64_t tick_ = 0;
  std::int64_t respawn_every_ = 10;  // ticks per second
  double reset_time_ = 0;            // s, SUMO's clock at the end of Reset
  double read_radius_ = 0;           // m, context subscription: max(sense_radius, ContactReach)
  Vec2 ego_front_{0, 0};             // m, map frame: the ego's SUMO position, as last set
  std::string ego_lane_;             // SUMO's lane of the ego after the last step ("" none)
  double ego_lane_pos_ = 0;          // m, its front's position on that lane
  std::vector<ArcInterval> zones_;   // route arc (front bumper) where SUMO drives the ego itself
  double last_front_s_ = 0;          // m, the ego's front along the route at the last SetEgo
  bool in_zone_ = false;             // SUMO drove the ego at the last SetEgo
  typename Api::Connection conn_;    // this backend's simulation (and server, for libtraci)
  const Route* route_ = nullptr;
  std::vector<std::string> tls_state_;
  std::vector<std::pair<double, double>> sizes_;  // length, width per uid
  std::vector<std::string> types_;                // SUMO vType id per uid ("" not asked yet)
};

}  // namespace sd
