#include "sumo_bridge/net_crop.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <utility>

#include "core/config_error.hpp"
#include "core/fnv_hash.hpp"
#include "core/runtime_failure.hpp"
#include "sumo_bridge/spawn_area.hpp"

extern char** environ;

namespace sd {
namespace fs = std::filesystem;
namespace {

std::string Hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// The last `lines` lines of `file` (what netconvert said last).
std::string LastLines(const fs::path& file, int lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string s; std::getline(in, s);)
    if (!s.empty()) all.push_back(s);
  std::string out;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0; i < all.size(); ++i)
    out += "\n  " + all[i];
  return out.empty() ? "\n  (no output)" : out;
}

// Runs `args` (args[0] found on PATH) with stdout and stderr into `log`; its exit status, or
// -1 when it could not be started or did not exit normally.
int RunLogged(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int err = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool SamePhases(const TrafficLight& tl, const pugi::xml_node& logic) {
  std::size_t k = 0;
  for (const pugi::xml_node& p : logic.children("phase")) {
    if (k >= tl.phases.size() || tl.phases[k].state != p.attribute("state").as_string()) return false;
    if (tl.phases[k].duration != p.attribute("duration").as_double()) return false;
    ++k;
  }
  return k == tl.phases.size();
}

// Which of map's edges and lights the cut net `file` holds (each light with our programme).
NetCrop ReadCrop(const RoadMap& map, const std::string& file) {
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str()))
    throw RuntimeFailure(file + ": cannot read the cut net (delete it; it is made again)");
  NetCrop crop;
  crop.file = file;
  crop.whole = false;
  crop.has_edge.assign(map.edges.size(), false);
  crop.same_light.assign(map.traffic_lights.size(), false);
  const pugi::xml_node net = doc.child("net");
  for (const pugi::xml_node& e : net.children("edge")) {
    if (!e.attribute("function").empty() && std::string(e.attribute("function").as_string()) != "normal") continue;
    const int k = map.FindEdge(e.attribute("id").as_string());
    if (k >= 0) crop.has_edge[k] = true;
  }
  for (const pugi::xml_node& logic : net.children("tlLogic")) {
    const int t = map.FindTrafficLight(logic.attribute("id").as_string());
    if (t >= 0 && map.traffic_lights[t].program_id == logic.attribute("programID").as_string())
      crop.same_light[t] = SamePhases(map.traffic_lights[t], logic);
  }
  return crop;
}

// A name no other thread or process writing into the same folder uses.
std::string UniqueSuffix() {
  static std::atomic<long> counter{0};
  return "." + std::to_string(getpid()) + "_" + std::to_string(counter++);
}

void RunNetconvert(const std::string& net_file, const std::vector<int>& edges, const RoadMap& map,
                   const fs::path& target) {
  const std::string suffix = UniqueSuffix();
  const fs::path list = target.string() + suffix + ".edges", tmp = target.string() + suffix + ".tmp",
                 log = target.string() + suffix + ".log";
  {
    std::ofstream out(list);
    for (int e : edges) out << map.edges[e].id << "\n";
    if (!out) throw RuntimeFailure(list.string() + ": cannot write the corridor's edge list (traffic.net_crop_cache)");
  }
  const int status =
      RunLogged({"netconvert", "--sumo-net-file", net_file, "--keep-edges.input-file", list.string(),
                 "--offset.disable-normalization", "true", "--xml-validation", "never", "--output-file", tmp.string()},
                log);
  std::error_code ec;
  fs::remove(list, ec);
  if (status != 0 || !fs::exists(tmp)) {
    const std::string said = LastLines(log, 8);
    fs::remove(log, ec);
    fs::remove(tmp, ec);
    throw RuntimeFailure(net_file + ": netconvert could not cut the net to the route's corridor (" +
                         std::to_string(edges.size()) + " edges; exit " + std::to_string(status) +
                         (status == -1 ? ", is netconvert (Debian package sumo) on PATH?" : "") + "); it said:" + said +
                         "\nset traffic.net_crop: off to run on the whole net");
  }
  fs::remove(log, ec);
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw RuntimeFailure(target.string() + ": cannot store the cut net: " + ec.message());
  }
}

}  // namespace

bool IsNetCropMode(const std::string& mode) { return mode == "auto" || mode == "on" || mode == "off"; }

bool CropsNet(const RoadMap& map, const std::string& net_file, const TrafficConfig& config) {
  const std::string& mode = config.net_crop;
  if (!IsNetCropMode(mode))
    throw ConfigError(net_file, "traffic.net_crop", "unknown value '" + mode + "'", "use auto, on or off");
  if (mode == "off") return false;
  const bool scenario = !config.route_files.empty() || !config.additional_files.empty();
  if (mode == "on" && config.spawn_radius <= 0)
    throw ConfigError(net_file, "traffic.net_crop", "'on' needs a corridor, but traffic.spawn_radius is 0 (anywhere)",
                      "set traffic.spawn_radius > 0 (m) or traffic.net_crop: off");
  if (mode == "on" && scenario)
    throw ConfigError(net_file, "traffic.net_crop", "'on' cannot cut a net that a SUMO scenario's files run on",
                      "remove traffic.net_crop (auto keeps the whole net for a scenario) or set it to off");
  if (mode == "on") return true;
  const Vec2 extent = map.bounds.max - map.bounds.min;
  return config.spawn_radius > 0 && !scenario && std::max(extent.x(), extent.y()) > kCropAutoExtent;
}

std::vector<std::vector<int>> JunctionEdges(const RoadMap& map) {
  std::vector<std::vector<int>> at(map.junctions.size());
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    const Edge& edge = map.edges[e];
    if (edge.kind != EdgeKind::Normal) continue;
    for (int j : {edge.from_junction, edge.to_junction})
      if (j >= 0 && j < static_cast<int>(at.size())) at[j].push_back(static_cast<int>(e));
  }
  return at;
}

std::vector<int> CorridorEdges(const RoadMap& map, const std::vector<std::vector<int>>& junction_edges,
                               const Route& route, double radius) {
  std::vector<int> normal;
  for (std::size_t e = 0; e < map.edges.size(); ++e)
    if (map.edges[e].kind == EdgeKind::Normal) normal.push_back(static_cast<int>(e));
  std::vector<int> near = EdgesNearRoute(map, normal, route, radius);
  for (int e : route.edge_indices)
    if (e >= 0 && map.edges[e].kind == EdgeKind::Normal) near.push_back(e);
  std::vector<bool> keep(map.edges.size(), false);
  for (int e : near) {
    keep[e] = true;
    for (int j : {map.edges[e].from_junction, map.edges[e].to_junction})
      if (j >= 0 && j < static_cast<int>(junction_edges.size()))
        for (int other : junction_edges[j]) keep[other] = true;
  }
  std::vector<int> out;
  for (std::size_t e = 0; e < keep.size(); ++e)
    if (keep[e]) out.push_back(static_cast<int>(e));
  return out;
}

NetCrop CropNet(const RoadMap& map, const std::string& net_file, std::uint64_t net_hash, const std::vector<int>& edges,
                const std::string& cache_dir) {
  std::uint64_t h = kFnv1aBasis;
  for (int e : edges) h = Fnv1a(h, map.edges[e].id.c_str(), map.edges[e].id.size() + 1);  // with the '\0' separator
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  if (ec)
    throw RuntimeFailure(cache_dir + ": cannot make the folder for cut nets (traffic.net_crop_cache): " + ec.message());
  const fs::path target = fs::path(cache_dir) / (Hex(net_hash) + "-" + Hex(h) + ".net.xml");
  if (!fs::exists(target)) RunNetconvert(net_file, edges, map, target);
  return ReadCrop(map, target.string());
}

NetCropper::NetCropper(const RoadMap& map, std::string net_file, const TrafficConfig& config)
    : map_(map), net_file_(std::move(net_file)), config_(config), crops_(CropsNet(map, net_file_, config)) {
  if (!crops_) return;
  junction_edges_ = JunctionEdges(map_);
  for (const Edge& e : map_.edges) normal_edges_ += e.kind == EdgeKind::Normal ? 1 : 0;
}

NetCrop NetCropper::For(const Route& route) {
  NetCrop whole;
  whole.file = net_file_;
  if (!crops_ || route.waypoints.empty()) return whole;
  const std::vector<int> edges = CorridorEdges(map_, junction_edges_, route, config_.spawn_radius + kCorridorMargin);
  const double fraction =
      static_cast<double>(edges.size()) / static_cast<double>(std::max<std::size_t>(1, normal_edges_));
  if (edges.size() >= normal_edges_ || (config_.net_crop == "auto" && fraction > kCropAutoMaxFraction)) return whole;
  if (net_hash_ == 0) net_hash_ = FileHash(net_file_);
  return CropNet(map_, net_file_, net_hash_, edges, NetCropCacheDir(config_.net_crop_cache));
}

std::uint64_t FileHash(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RuntimeFailure(file + ": cannot read the net to hash it (traffic.net_crop)");
  std::uint64_t h = kFnv1aBasis;
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = Fnv1a(h, buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return h;
}

std::string NetCropCacheDir(const std::string& configured) {
  if (!configured.empty()) return configured;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return (fs::path(xdg) / "sumodrive/net_crops").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".cache/sumodrive/net_crops").string();
  return (fs::temp_directory_path() / "sumodrive_net_crops").string();
}

}  // namespace sd
