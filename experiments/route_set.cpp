#include "experiments/route_set.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <set>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"

namespace sd {
namespace fs = std::filesystem;
namespace {
// A scalar of a routes file as text (an id, a split, an edge); ConfigError naming `key` otherwise.
std::string RouteText(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar() || n.Scalar().empty())
    throw ConfigError(file, key,
                      std::string("expected a name, got ") + (n.IsSequence() ? "a list"
                                                              : n.IsMap()    ? "a mapping"
                                                                             : "nothing"));
  return n.Scalar();
}
}  // namespace

std::vector<RouteSpec> ReadRouteFile(const std::string& file) {
  if (!fs::is_regular_file(file))
    throw ConfigError(file, "routes", fs::exists(file) ? "route file is not a file" : "route file not found",
                      "give routes_file, or random_routes: {count, min_length, max_length, seed}");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["routes"] || !root["routes"].IsSequence())
    throw ConfigError(file, "routes", "expected a mapping with a list 'routes:' of {id, split, edges}",
                      "see networks/town01/routes.yaml");
  std::vector<RouteSpec> out;
  int k = 0;
  for (const auto& r : root["routes"]) {
    const std::string where = "routes[" + std::to_string(k++) + "]";
    if (!r.IsMap() || !r["id"] || !r["edges"] || !r["edges"].IsSequence())
      throw ConfigError(file, where, "each route needs 'id' and a list 'edges'");
    RouteSpec s;
    s.id = RouteText(r["id"], file, where + ".id");
    s.split = r["split"] ? RouteText(r["split"], file, where + ".split") : "test";
    if (s.split != "train" && s.split != "test")
      throw ConfigError(file, where + ".split", "expected train or test, got '" + s.split + "'");
    for (const auto& e : r["edges"]) s.edges.push_back(RouteText(e, file, where + ".edges"));
    for (const RouteSpec& other : out)
      if (other.id == s.id) throw ConfigError(file, where + ".id", "route id '" + s.id + "' is given twice");
    out.push_back(std::move(s));
  }
  return out;
}

namespace {
// Edges of passenger-car lanes long enough to start or end a route on.
std::vector<int> RouteEndEdges(const RoadMap& map) {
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
  return edges;
}

double EdgesLength(const RoadMap& map, const std::vector<std::string>& ids) {
  double length = 0;
  for (const std::string& id : ids) length += map.edges[map.FindEdge(id)].length;
  return length;
}

std::string SkipNote(const RouteCheckTally* tally) {
  if (!tally || tally->total() == 0) return "";
  return " (the route check turned down " + std::to_string(tally->total()) + " more the ego cannot drive)";
}
}  // namespace

std::vector<Route> RandomRoutes(TrafficSim& sim, int count, double min_length, double max_length, int seed,
                                const std::string& prefix, const RouteCheckOptions& check, RouteCheckTally* tally) {
  const RoadMap& map = sim.map();
  const std::vector<int> edges = RouteEndEdges(map);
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
    if (const auto defect = CheckRoute(map, ids, check)) {
      const double length = EdgesLength(map, ids);  // count only routes the length would keep
      if (tally && length >= min_length && length <= max_length) ++tally->checked, tally->Add(*defect);
      continue;
    }
    try {
      Route r = BuildRoute(map, ids, prefix + std::to_string(out.size()));
      if (r.length < min_length || r.length > max_length) continue;
      if (tally) ++tally->checked;
      out.push_back(std::move(r));
    } catch (const ConfigError&) {
      continue;
    }
  }
  if (static_cast<int>(out.size()) < count)
    throw ConfigError(map.source_file, "random_routes",
                      "found only " + std::to_string(out.size()) + " of " + std::to_string(count) + " routes of " +
                          std::to_string(static_cast<int>(min_length)) + "-" +
                          std::to_string(static_cast<int>(max_length)) + " m" + SkipNote(tally),
                      "widen the length range or ask for fewer routes");
  return out;
}

void ReportRouteSkips(const RouteCheckTally& tally) {
  if (tally.total() == 0) return;
  std::string kinds;
  for (const auto& [kind, n] : tally.skipped) kinds += (kinds.empty() ? "" : ", ") + kind + ": " + std::to_string(n);
  std::fprintf(stderr, "sumodrive: random_routes: skipped %d of %d planned routes the ego cannot drive (%s)\n",
               tally.total(), tally.checked, kinds.c_str());
  for (const std::string& e : tally.examples) std::fprintf(stderr, "  %s\n", e.c_str());
}

RouteCheckOptions RouteCheckOf(const ExperimentConfig& config) {
  RouteCheckOptions o;
  o.allow_turnarounds = config.routes.allow_turnarounds;
  o.min_turn_radius = MinTurnRadius(config.env.vehicle.wheelbase, config.env.vehicle.max_steer);
  o.lane_change_length = RouteBuildOptions{}.lane_change_min;
  return o;
}

std::string RouteFileOf(const ExperimentConfig& config) {
  if (!config.routes.file.empty()) return config.routes.file;
  return (fs::path(config.network).parent_path() / "routes.yaml").string();
}

std::vector<RouteSpec> SelectedRouteSpecs(const ExperimentConfig& config) {
  const RouteSource& src = config.routes;
  std::vector<RouteSpec> out;
  for (RouteSpec& spec : ReadRouteFile(RouteFileOf(config))) {
    const bool wanted = src.ids.empty() ? (src.split == "all" || spec.split == src.split)
                                        : std::find(src.ids.begin(), src.ids.end(), spec.id) != src.ids.end();
    if (wanted) out.push_back(std::move(spec));
  }
  return out;
}

std::vector<Route> PlanRoutes(const ExperimentConfig& config, TrafficSim& sim, RouteCheckTally* tally) {
  const RouteSource& src = config.routes;
  const RouteCheckOptions check = RouteCheckOf(config);
  std::vector<Route> routes;
  if (src.random_count > 0) {
    routes = RandomRoutes(sim, src.random_count, src.random_min_length, src.random_max_length, src.random_seed,
                          fs::path(config.network).stem().stem().string() + "_random_", check, tally);
  } else {
    const std::string file = RouteFileOf(config);
    for (const RouteSpec& spec : SelectedRouteSpecs(config)) {
      if (const auto defect = CheckRoute(sim.map(), spec.edges, check))
        throw ConfigError(file, "route " + spec.id + " (" + defect->where + ")", defect->problem, defect->hint);
      routes.push_back(BuildRoute(sim.map(), spec.edges, spec.id, {}, file));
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
