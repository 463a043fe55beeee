#include "experiments/route_set.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <random>
#include <set>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"

namespace sd {
namespace fs = std::filesystem;

std::vector<RouteSpec> ReadRouteFile(const std::string& file) {
  if (!fs::exists(file))
    throw ConfigError(file, "routes", "route file not found",
                      "give routes_file, or random_routes: {count, min_length, max_length, seed}");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["routes"] || !root["routes"].IsSequence())
    throw ConfigError(file, "routes", "expected a list 'routes:' of {id, split, edges}");
  std::vector<RouteSpec> out;
  int k = 0;
  for (const auto& r : root["routes"]) {
    RouteSpec s;
    const std::string where = "routes[" + std::to_string(k++) + "]";
    if (!r.IsMap() || !r["id"] || !r["edges"] || !r["edges"].IsSequence())
      throw ConfigError(file, where, "each route needs 'id' and a list 'edges'");
    try {  // a map or list where a name goes (fuzzed: yaml-cpp's bad conversion escaped)
      s.id = r["id"].as<std::string>();
      s.split = r["split"] ? r["split"].as<std::string>() : "test";
      for (const auto& e : r["edges"]) s.edges.push_back(e.as<std::string>());
    } catch (const YAML::Exception&) {
      throw ConfigError(file, where, "id, split and edges must be names (strings)", "e.g. {id: r1, edges: [A0B0]}");
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Route> RandomRoutes(TrafficSim& sim, int count, double min_length, double max_length, int seed,
                                const std::string& prefix) {
  const RoadMap& map = sim.map();
  std::vector<int> edges;
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    const Edge& edge = map.edges[e];
    if (edge.kind != EdgeKind::Normal || edge.length < 15) continue;
    bool car = false;
    for (int l : edge.lanes) car = car || map.lanes[l].drivable;
    if (car) edges.push_back(static_cast<int>(e));
  }
  if (edges.size() < 2)
    throw ConfigError(map.source_file, "random_routes", "the network has fewer than two edges for cars");
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::uniform_int_distribution<std::size_t> pick(0, edges.size() - 1);
  std::vector<Route> out;
  const int max_attempts = 200 * std::max(1, count);
  for (int attempt = 0; attempt < max_attempts && static_cast<int>(out.size()) < count; ++attempt) {
    const int a = edges[pick(rng)], b = edges[pick(rng)];
    if (a == b) continue;
    const std::vector<std::string> ids = sim.FindRoute(map.edges[a].id, map.edges[b].id);
    if (ids.size() < 2) continue;
    std::set<std::string> unique(ids.begin(), ids.end());
    if (unique.size() != ids.size()) continue;
    try {
      Route r = BuildRoute(map, ids, prefix + std::to_string(out.size()));
      if (r.length < min_length || r.length > max_length) continue;
      out.push_back(std::move(r));
    } catch (const ConfigError&) {
      continue;
    }
  }
  if (static_cast<int>(out.size()) < count)
    throw ConfigError(map.source_file, "random_routes",
                      "found only " + std::to_string(out.size()) + " of " + std::to_string(count) + " routes of " +
                          std::to_string(static_cast<int>(min_length)) + "-" +
                          std::to_string(static_cast<int>(max_length)) + " m",
                      "widen the length range or ask for fewer routes");
  return out;
}

std::vector<Route> PlanRoutes(const ExperimentConfig& config, TrafficSim& sim) {
  const RouteSource& src = config.routes;
  std::vector<Route> routes;
  if (src.random_count > 0) {
    routes = RandomRoutes(sim, src.random_count, src.random_min_length, src.random_max_length, src.random_seed,
                          fs::path(config.network).stem().stem().string() + "_random_");
  } else {
    std::string file = src.file;
    if (file.empty()) file = (fs::path(config.network).parent_path() / "routes.yaml").string();
    for (const RouteSpec& spec : ReadRouteFile(file)) {
      const bool wanted = src.ids.empty() ? (src.split == "all" || spec.split == src.split)
                                          : std::find(src.ids.begin(), src.ids.end(), spec.id) != src.ids.end();
      if (wanted) routes.push_back(BuildRoute(sim.map(), spec.edges, spec.id, {}, file));
    }
    for (const std::string& id : src.ids) {
      bool found = false;
      for (const Route& r : routes) found = found || r.name == id;
      if (!found) throw ConfigError(config.file, "routes", "route '" + id + "' is not in " + file);
    }
    if (routes.empty())
      throw ConfigError(config.file, "routes", "no route with split '" + src.split + "' in " + file,
                        "use routes: train | test | all, or list route ids");
  }
  if (src.limit >= 0 && static_cast<int>(routes.size()) > src.limit) routes.resize(src.limit);
  return routes;
}

}  // namespace sd
