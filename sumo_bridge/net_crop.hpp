// SUMO's copy of a city-sized net, cut to an episode's route corridor (traffic.net_crop).
// SUMO loads the whole net at every Reset and keeps it in memory (396 MB for the 34 MB,
// 15 x 11 km grid of scripts/make_large_net), while an episode only meets the part of the city
// around its route: the background spawns within spawn_radius of it (spawn_area.hpp), the
// lights are read within 250 m, the sensors see less. So each episode SUMO gets the net cut by
// netconvert (--keep-edges.input-file, ids, programmes, crossings and walking areas kept,
// coordinates unchanged) to the corridor, cached per (net, edge set). Our own RoadMap stays the
// whole net; NetCrop says which of its edges and lights SUMO has. Map frame, metres.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/road_map.hpp"
#include "core/route.hpp"
#include "core/traffic_sim.hpp"

namespace sd {

// m: `auto` cuts only nets whose lanes span more than this (either way); the bundled towns
// span at most 1.2 km, so their episodes are unchanged.
inline constexpr double kCropAutoExtent = 4000.0;
// m beyond spawn_radius kept around the route: past the lights read near the route (250 m)
// and the cameras' draw distance at `high` (200 m).
inline constexpr double kCorridorMargin = 300.0;
// `auto` keeps the whole net when the corridor holds more than this fraction of its edges.
inline constexpr double kCropAutoMaxFraction = 0.5;

// The values traffic.net_crop may take: auto, on, off.
bool IsNetCropMode(const std::string& mode);

// Whether episodes on `map` (read from `net_file`) get a cut net under `config`: `on`, or
// `auto` on a net more than kCropAutoExtent across, each only with spawn_radius > 0 and no
// scenario route or additional files (their demand and detectors may lie anywhere). Throws
// ConfigError naming traffic.net_crop for an unknown value, or `on` where it cannot cut.
bool CropsNet(const RoadMap& map, const std::string& net_file, const TrafficConfig& config);

// The normal edges (indices into map.edges, ascending) SUMO needs for an episode on `route`:
// those whose first lane passes within `radius` of the route (EdgesNearRoute), the route's
// own, and every normal edge that starts or ends at a junction of one of those, so that each
// junction the corridor reaches keeps all its links, crossings and walking areas (as in the
// whole net). `junction_edges[j]`: the normal edges at junction j (JunctionEdges).
std::vector<int> CorridorEdges(const RoadMap& map, const std::vector<std::vector<int>>& junction_edges,
                               const Route& route, double radius);

// Per junction of `map`, the normal edges that start or end there.
std::vector<std::vector<int>> JunctionEdges(const RoadMap& map);

// What SUMO loads for one episode.
struct NetCrop {
  std::string file;              // the .net.xml (the whole net's when not cut)
  bool whole = true;             // not cut: every edge and light below is SUMO's
  std::vector<bool> has_edge;    // per map.edges (normal edges): SUMO has it (empty when whole)
  std::vector<bool> same_light;  // per map.traffic_lights: SUMO has it with our links and phases
};

// Cuts `net_file` (FNV-1a hash `net_hash`, FileHash) to `edges` with netconvert, or takes the
// cut from `cache_dir` (made if missing; file <net hash>-<edge set hash>.net.xml, written to a
// temporary name and renamed). Throws RuntimeFailure naming the net and netconvert's last
// output lines when netconvert fails.
NetCrop CropNet(const RoadMap& map, const std::string& net_file, std::uint64_t net_hash, const std::vector<int>& edges,
                const std::string& cache_dir);

// The net SUMO loads for each episode of one backend under traffic.net_crop.
class NetCropper {
 public:
  // Throws ConfigError as CropsNet does.
  NetCropper(const RoadMap& map, std::string net_file, const TrafficConfig& config);

  bool crops() const { return crops_; }  // CropsNet
  // The whole net when not cropping, for an empty route, when the corridor is the whole net,
  // or under `auto` when it holds more than kCropAutoMaxFraction of the edges; else the cut
  // (CorridorEdges within spawn_radius + kCorridorMargin, CropNet). Throws as CropNet does.
  NetCrop For(const Route& route);

 private:
  const RoadMap& map_;
  std::string net_file_;
  TrafficConfig config_;
  bool crops_ = false;
  std::vector<std::vector<int>> junction_edges_;  // JunctionEdges (when cropping)
  std::size_t normal_edges_ = 0;                  // how many normal edges the net has
  std::uint64_t net_hash_ = 0;                    // FileHash, on the first cut (0: not yet)
};

// 64-bit FNV-1a of a file's bytes; RuntimeFailure when it cannot be read.
std::uint64_t FileHash(const std::string& file);

// `configured` when given, else $XDG_CACHE_HOME/sumodrive/net_crops, ~/.cache/sumodrive/net_crops,
// or the temp folder's sumodrive_net_crops.
std::string NetCropCacheDir(const std::string& configured);

}  // namespace sd
