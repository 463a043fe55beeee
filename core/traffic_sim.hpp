// TrafficSim: what the co-simulation needs from a traffic simulator (SUMO via libsumo or
// libtraci, implemented in sumo_bridge/). The ego is our own dynamics; the simulator moves
// everything else and is told where the ego is every tick so its traffic reacts to it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/road_map.hpp"
#include "core/route.hpp"
#include "core/town_model.hpp"
#include "core/world_state.hpp"

namespace sd {

struct TrafficConfig {
  int vehicles = 50;                // background vehicles kept alive (re-spawned to hold density)
  int pedestrians = 50;             // walking pedestrians kept alive
  double sense_radius = 60.0;       // m, actors within this distance are sensed (observation, agents);
                                    // the monitors also see every actor near enough to touch the ego
  double vehicle_min_trip = 200.0;  // m, shortest background trip
  // m: background trips start and end on edges this near the ego's route (0: anywhere on the
  // net); 1,000 m reaches every edge of the bundled towns from each of their routes, so there it
  // changes nothing (sumo_bridge/spawn_area.hpp).
  double spawn_radius = 1000.0;
  // SUMO's copy of the net cut each episode to the route's corridor (sumo_bridge/net_crop.hpp):
  // auto (nets more than 4 km across), on, off. Our map stays whole either way.
  std::string net_crop = "auto";
  std::string net_crop_cache;  // folder of the cut nets ("": $XDG_CACHE_HOME/sumodrive/net_crops)
  // Signal programmes (sumo_bridge/signal_programmes.hpp says what each does).
  std::string signal_mode = "sumo";       // sumo | static (= scaled) | actuated | delay_based | off
  double cycle_scale = 1.0;               // green/red phase durations x this
  double yellow_scale = 1.0;              // yellow phase durations x this
  double all_red = 0.0;                   // s of all-red clearance after every yellow
  std::string signal_convention = "net";  // net | eu (red+yellow before green) | us (right on red)
  double red_light_runners = 0.0;         // fraction of background vehicles that run fresh reds
  double red_runner_time = 3.0;           // s: a red younger than this is run (jmDriveAfterRedTime)
  double ego_min_gap = 2.0;               // m, minGap of the ego's SUMO type
  std::string backend = "libsumo";        // libsumo | libtraci
  bool sumo_warnings = false;             // pass SUMO's warnings through
  double dt = 0.1;                        // s per tick: SUMO's step and action-step length (the env sets it)
  // A SUMO scenario as the background (scenario.sumocfg, traffic.route_files, ...): its demand
  // and programmes run with the ego injected; absolute paths, loaded every episode.
  std::vector<std::string> route_files;       // trips, flows, vTypes (SUMO -r)
  std::vector<std::string> additional_files;  // TLS programmes, detectors, stops (before ours)
  double begin = 0;                           // s, SUMO's clock at each episode's start
};

class TrafficSim {
 public:
  virtual ~TrafficSim() = default;

  virtual const RoadMap& map() const = 0;  // town()->map
  // The network's read-only model, shared with everything else that drives this town.
  virtual std::shared_ptr<const TownModel> town() const = 0;
  virtual const char* backend_name() const = 0;

  // (Re)starts the traffic for one episode: background traffic from `seed`, the ego as a
  // SUMO vehicle on `route` at its first waypoint. Deterministic in (config, seed, route).
  virtual void Reset(std::uint64_t seed, const Route& route, const EgoState& ego) = 0;
  // Pushes the ego's pose and speed into the simulator (before Step).
  virtual void SetEgo(const EgoState& ego, double route_s) = 0;
  // Advances the traffic by one tick (TrafficConfig::dt s).
  virtual void Step() = 0;
  // The simulator's own clock, s, since the end of Reset (0 at the episode's first
  // observation): equals ticks x dt when the simulator honours the tick length.
  virtual double SimSeconds() = 0;
  // Reads actors near the ego and every stop line's signal state into `world`.
  virtual void Read(WorldState& world) = 0;

  // Background population for the next Reset (ROACH draws the traffic density per episode).
  virtual void SetPopulation(int vehicles, int pedestrians) = 0;
  // How many background vehicles and pedestrians live in the whole simulation now.
  virtual void Population(int* vehicles, int* pedestrians) = 0;

  // Shortest drivable edge sequence from `from_edge` to `to_edge` (SUMO's router);
  // empty when unreachable.
  virtual std::vector<std::string> FindRoute(const std::string& from_edge, const std::string& to_edge) = 0;
};

}  // namespace sd
