#include "core/route_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace sd {
namespace {

constexpr int kMaxViaLanes = 8;  // internal lanes of one link (SUMO splits a link at most a few times)

std::string Metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f m", v);
  return buf;
}

// The first internal lane of link `c` that passenger cars may not use, -1 if none.
int ForbiddenVia(const RoadMap& map, const Connection& c) {
  int via = c.via_lane;
  for (int guard = 0; via >= 0 && guard < kMaxViaLanes; ++guard) {
    if (!map.lanes[via].drivable) return via;
    int next = -1;
    for (const Connection& n : map.lanes[via].out)
      if (n.to_lane == c.to_lane) next = n.via_lane;
    via = next;
  }
  return -1;
}

// A link of the route from lane `from` (edge i) to lane `to` (edge i + 1) and what it allows.
struct Candidate {
  int from = -1, to = -1;
  bool turnaround = false;  // a turnaround the options do not allow
  int forbidden_via = -1;   // an internal lane cars may not use
  double turn_radius = 0;   // m, of a turnaround: half the distance between the two lanes' ends
  bool usable() const { return !turnaround && forbidden_via < 0; }
};

// One CheckRoute call: a sweep over the edges holding the lanes the ego can be on when it
// enters (entry_) and leaves (exit_) the current edge.
class RouteChecker {
 public:
  RouteChecker(const RoadMap& map, const std::vector<std::string>& ids, const RouteCheckOptions& opt)
      : map_(map), ids_(ids), opt_(opt) {}

  std::optional<RouteDefect> Run() {
    if (!ResolveEdges()) return defect_;
    entry_ = CarLanes(0);
    for (std::size_t i = 0; i + 1 < edges_.size(); ++i) {
      exit_ = ExitLanes(i);
      if (!EnterNext(i)) return defect_;
    }
    return std::nullopt;
  }

 private:
  void Fail(RouteDefectKind kind, std::string where, std::string problem, std::string hint) {
    defect_ = RouteDefect{kind, std::move(where), std::move(problem), std::move(hint)};
  }

  std::vector<int> CarLanes(std::size_t i) const {
    std::vector<int> out;
    for (int l : map_.edges[edges_[i]].lanes)
      if (map_.lanes[l].drivable) out.push_back(l);
    return out;
  }

  bool ResolveEdges() {
    for (const std::string& id : ids_) {
      const int e = map_.FindEdge(id);
      if (e < 0) {
        Fail(RouteDefectKind::UnknownEdge, id, "edge '" + id + "' is not in the network " + map_.source_file,
             "check the route's edge ids against the .net.xml");
        return false;
      }
      edges_.push_back(e);
      if (CarLanes(edges_.size() - 1).empty()) {
        Fail(RouteDefectKind::NoCarLane, id, "edge '" + id + "' has no lane that passenger cars may use",
             "routes may use only edges that allow passenger cars (the ego's class)");
        return false;
      }
    }
    if (edges_.empty()) Fail(RouteDefectKind::NotConnected, "", "the route has no edges", "give at least one edge");
    return !edges_.empty();
  }

  int Changes(int a, int b) const { return std::abs(map_.lanes[a].index_in_edge - map_.lanes[b].index_in_edge); }

  // Lane changes edge i has room for (the edge's length over lane_change_length).
  int Room(std::size_t i) const {
    return static_cast<int>(std::floor(map_.edges[edges_[i]].length / opt_.lane_change_length));
  }

  // The lanes of edge i the ego can reach from an entry lane within the edge's length.
  std::vector<int> ExitLanes(std::size_t i) const {
    if (i == 0) return entry_;  // the ego starts on the lane the route builder picks
    std::vector<int> out;
    for (int b : CarLanes(i))
      for (int a : entry_)
        if (Changes(a, b) <= Room(i)) {
          out.push_back(b);
          break;
        }
    return out;
  }

  Candidate Classify(int from, const Connection& c) const {
    Candidate k;
    k.from = from;
    k.to = c.to_lane;
    k.forbidden_via = ForbiddenVia(map_, c);
    if (c.dir == TurnDir::UTurn) {
      const Lane& a = map_.lanes[from];
      const Lane& b = map_.lanes[c.to_lane];
      k.turn_radius = (a.shape.empty() || b.shape.empty()) ? 0.0 : 0.5 * (a.shape.back() - b.shape.front()).norm();
      k.turnaround = !opt_.allow_turnarounds || k.turn_radius < opt_.min_turn_radius;
    }
    return k;
  }

  // Every car link from edge i to edge i + 1.
  std::vector<Candidate> Candidates(std::size_t i) const {
    const std::vector<int> next = CarLanes(i + 1);
    std::vector<Candidate> out;
    for (int from : CarLanes(i))
      for (const Connection& c : map_.lanes[from].out)
        if (std::find(next.begin(), next.end(), c.to_lane) != next.end()) out.push_back(Classify(from, c));
    return out;
  }

  bool EnterNext(std::size_t i) {
    const std::vector<Candidate> links = Candidates(i);
    std::vector<int> entered;
    for (const Candidate& k : links)
      if (k.usable() && std::find(exit_.begin(), exit_.end(), k.from) != exit_.end() &&
          std::find(entered.begin(), entered.end(), k.to) == entered.end())
        entered.push_back(k.to);
    if (!entered.empty()) {
      entry_ = std::move(entered);
      return true;
    }
    Explain(i, links);
    return false;
  }

  void Explain(std::size_t i, const std::vector<Candidate>& links);
  void ExplainLaneChange(std::size_t i, const std::vector<Candidate>& links);
  void ExplainTurnaround(const Candidate& k, std::size_t i);

  std::string LinkName(const Candidate& k) const { return map_.lanes[k.from].id + " -> " + map_.lanes[k.to].id; }

  const RoadMap& map_;
  const std::vector<std::string>& ids_;
  const RouteCheckOptions& opt_;
  std::vector<int> edges_;
  std::vector<int> entry_, exit_;  // lane indices of the current edge
  std::optional<RouteDefect> defect_;
};

// Why no lane of edge i + 1 can be entered: the first reason of lane change, turnaround,
// forbidden internal lane, no link at all.
void RouteChecker::Explain(std::size_t i, const std::vector<Candidate>& links) {
  const std::string &a = ids_[i], &b = ids_[i + 1];
  for (const Candidate& k : links)
    if (k.usable()) return ExplainLaneChange(i, links);
  for (const Candidate& k : links)
    if (k.turnaround) return ExplainTurnaround(k, i);
  for (const Candidate& k : links)
    if (k.forbidden_via >= 0)
      return Fail(RouteDefectKind::NotConnected, LinkName(k),
                  "the link from edge '" + a + "' to '" + b + "' runs over internal lane '" +
                      map_.lanes[k.forbidden_via].id + "', which passenger cars may not use",
                  "route around this junction");
  Fail(RouteDefectKind::NotConnected, a, "edges '" + a + "' and '" + b + "' do not connect for cars",
       "consecutive route edges must be joined by a junction connection for cars");
}

void RouteChecker::ExplainLaneChange(std::size_t i, const std::vector<Candidate>& links) {
  int need = std::numeric_limits<int>::max(), lane = -1;
  for (const Candidate& k : links)
    for (int a : entry_)
      if (k.usable() && Changes(a, k.from) < need) need = Changes(a, k.from), lane = k.from;
  const std::string& id = ids_[i];
  Fail(RouteDefectKind::LaneChange, id,
       "edge '" + id + "' is " + Metres(map_.edges[edges_[i]].length) + " long: reaching lane '" + map_.lanes[lane].id +
           "', the one linked to '" + ids_[i + 1] + "', takes " + std::to_string(need) +
           " lane change(s) from the lane the route enters on, and each needs " + Metres(opt_.lane_change_length),
       "route the ego so that it enters this edge on a lane linked to the next edge");
}

void RouteChecker::ExplainTurnaround(const Candidate& k, std::size_t i) {
  const std::string why = opt_.allow_turnarounds ? "its turning radius is " + Metres(k.turn_radius) +
                                                       ", below the ego's " + Metres(opt_.min_turn_radius)
                                                 : "turnarounds are not allowed";
  Fail(RouteDefectKind::Turnaround, LinkName(k),
       "the only link from edge '" + ids_[i] + "' to '" + ids_[i + 1] + "' is a turnaround (U-turn) and " + why,
       opt_.allow_turnarounds ? "give a route without this U-turn"
                              : "give a route without U-turns, or set `scenario: {allow_turnarounds: true}` to allow "
                                "those the ego's turning circle fits");
}

}  // namespace

const char* RouteDefectName(RouteDefectKind kind) {
  switch (kind) {
    case RouteDefectKind::UnknownEdge:
      return "unknown_edge";
    case RouteDefectKind::NoCarLane:
      return "vehicle_class";
    case RouteDefectKind::NotConnected:
      return "not_connected";
    case RouteDefectKind::Turnaround:
      return "turnaround";
    case RouteDefectKind::LaneChange:
      return "lane_change";
  }
  return "unknown";
}

int RouteCheckTally::total() const {
  int n = 0;
  for (const auto& [kind, count] : skipped) n += count;
  return n;
}

void RouteCheckTally::Add(const RouteDefect& defect) {
  ++skipped[RouteDefectName(defect.kind)];
  constexpr std::size_t kExamples = 5;
  if (examples.size() < kExamples) examples.push_back(defect.where + ": " + defect.problem);
}

double MinTurnRadius(double wheelbase, double max_steer) {
  return max_steer > 0 ? wheelbase / std::tan(max_steer) : std::numeric_limits<double>::infinity();
}

std::optional<RouteDefect> CheckRoute(const RoadMap& map, const std::vector<std::string>& edge_ids,
                                      const RouteCheckOptions& options) {
  return RouteChecker(map, edge_ids, options).Run();
}

}  // namespace sd
