#include "core/route_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/config_error.hpp"

namespace sd {
namespace {

struct Piece {
  Polyline line;
  int lane;
};

// The connection of `from_lane` that leads to `to_lane`, nullptr if none.
const Connection* FindLink(const RoadMap& map, int from_lane, int to_lane) {
  for (const Connection& c : map.lanes[from_lane].out)
    if (c.to_lane == to_lane) return &c;
  return nullptr;
}

// Blends from lane a to lane b along one edge (a lane change in the middle of the edge).
Polyline BlendLanes(const Polyline& a, const Polyline& b, double spacing) {
  Polyline ra = ResamplePolyline(a, spacing);
  const double la = PolylineLength(a), lb = PolylineLength(b);
  Polyline out;
  out.reserve(ra.size());
  std::vector<double> sa = CumulativeLength(ra);
  for (std::size_t i = 0; i < ra.size(); ++i) {
    const double u = la > 0 ? sa[i] / la : 0;
    const Vec2 pb = PoseAtArcLength(b, u * lb).position();
    double w = std::clamp((u - 0.25) / 0.5, 0.0, 1.0);
    w = w * w * (3 - 2 * w);  // smoothstep
    out.push_back(ra[i] * (1 - w) + pb * w);
  }
  return out;
}

void Append(std::vector<Piece>& pieces, Polyline line, int lane) {
  if (line.size() >= 2) pieces.push_back({std::move(line), lane});
}

// One BuildRoute call as its steps; each step fills the members the next one reads.
class RouteAssembler {
 public:
  RouteAssembler(const RoadMap& map, const std::vector<std::string>& edge_ids, const std::string& name,
                 const RouteBuildOptions& opt, const std::string& where)
      : map_(map), edge_ids_(edge_ids), name_(name), opt_(opt), where_(where), n_(edge_ids.size()) {}

  Route Build();

 private:
  [[noreturn]] void Fail(const std::string& problem, const std::string& hint = "") const {
    throw ConfigError(where_, "route " + name_, problem, hint);
  }
  // Input checks.
  void ResolveEdges();
  void RejectRepeatedEdges() const;
  void CollectDrivableLanes();
  // Lane choice: dynamic programme over (edge, entry lane) -> (exit lane), cost = lane changes.
  void ChooseLanes();
  void InitLaneCosts();
  void RelaxWithinEdge(std::size_t i);
  bool RelaxIntoNextEdge(std::size_t i);
  void Backtrack();
  // Geometry.
  void BuildPieces();
  void AppendEdgePiece(std::size_t i);
  void AppendJunctionPieces(std::size_t i);
  void JoinPieces();
  void ResampleWaypoints();
  void AddStops();
  // GNSS targets.
  void AddTargets();
  void AddTarget(std::vector<GnssTarget>& targets, double s, RouteCommand cmd) const;
  void AddJunctionTargets(std::vector<GnssTarget>& targets, std::size_t k) const;
  void FillTargetGaps(const std::vector<GnssTarget>& targets);

  const RoadMap& map_;
  const std::vector<std::string>& edge_ids_;
  const std::string& name_;
  const RouteBuildOptions& opt_;
  const std::string& where_;
  const std::size_t n_;  // number of edges
  Route route_;
  std::vector<std::vector<int>> lanes_;  // drivable lanes per edge
  // Per edge i and lane index into lanes_[i]: lane changes needed to enter / leave edge i
  // on that lane; the entry lane an exit comes from, the previous edge's exit an entry comes from.
  std::vector<std::vector<double>> entry_cost_, exit_cost_;
  std::vector<std::vector<int>> exit_from_, entry_from_;
  std::vector<int> entry_, exit_;  // chosen entry and exit lane per edge (index into lanes_[i])
  std::vector<Piece> pieces_;
  std::vector<std::pair<std::size_t, const Connection*>> links_;  // piece index after which a link starts
  Polyline all_;                                                  // the joined pieces
  std::vector<int> seg_lane_;                                     // lane of segment k (all_[k] -> all_[k+1])
  std::vector<double> piece_end_s_;                               // m of the joined line at the end of each piece
};

Route RouteAssembler::Build() {
  route_.name = name_;
  route_.edges = edge_ids_;
  if (edge_ids_.empty()) Fail("route has no edges");
  ResolveEdges();
  RejectRepeatedEdges();
  CollectDrivableLanes();
  ChooseLanes();
  BuildPieces();
  JoinPieces();
  ResampleWaypoints();
  AddStops();
  AddTargets();
  return std::move(route_);
}

void RouteAssembler::ResolveEdges() {
  for (const std::string& id : edge_ids_) {
    const int e = map_.FindEdge(id);
    if (e < 0)
      Fail("edge '" + id + "' is not in the network " + map_.source_file,
           "check the route's edge ids against the .net.xml");
    route_.edge_indices.push_back(e);
  }
}

void RouteAssembler::RejectRepeatedEdges() const {
  for (std::size_t i = 0; i + 1 < n_; ++i)
    for (std::size_t j = i + 1; j < n_; ++j)
      if (route_.edge_indices[i] == route_.edge_indices[j])
        Fail("edge '" + edge_ids_[i] + "' appears twice", "split the route so that no edge is driven twice");
}

void RouteAssembler::CollectDrivableLanes() {
  lanes_.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    for (int l : map_.edges[route_.edge_indices[i]].lanes)
      if (map_.lanes[l].drivable) lanes_[i].push_back(l);
    if (lanes_[i].empty())
      Fail("edge '" + edge_ids_[i] + "' has no lane for cars", "routes may use only edges that allow passenger cars");
  }
}

void RouteAssembler::ChooseLanes() {
  InitLaneCosts();
  for (std::size_t i = 0; i < n_; ++i) {
    RelaxWithinEdge(i);
    if (i + 1 == n_) break;
    if (!RelaxIntoNextEdge(i))
      Fail("edges '" + edge_ids_[i] + "' and '" + edge_ids_[i + 1] + "' do not connect",
           "consecutive route edges must be joined by a junction connection for cars");
  }
  Backtrack();
}

void RouteAssembler::InitLaneCosts() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  entry_cost_.resize(n_);
  exit_cost_.resize(n_);
  exit_from_.resize(n_);
  entry_from_.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    entry_cost_[i].assign(lanes_[i].size(), kInf);
    exit_cost_[i].assign(lanes_[i].size(), kInf);
    exit_from_[i].assign(lanes_[i].size(), -1);
    entry_from_[i].assign(lanes_[i].size(), -1);
  }
  for (std::size_t a = 0; a < lanes_[0].size(); ++a) entry_cost_[0][a] = 0.01 * a;  // prefer right
}

// Exit lane b of edge i from its best entry lane a: one unit of cost per lane changed.
void RouteAssembler::RelaxWithinEdge(std::size_t i) {
  for (std::size_t b = 0; b < lanes_[i].size(); ++b)
    for (std::size_t a = 0; a < lanes_[i].size(); ++a) {
      const double c = entry_cost_[i][a] + std::abs(static_cast<double>(a) - static_cast<double>(b));
      if (c < exit_cost_[i][b]) {
        exit_cost_[i][b] = c;
        exit_from_[i][b] = static_cast<int>(a);
      }
    }
}

// Entry lanes of edge i + 1 reached through a connection from a reachable exit lane of
// edge i; false when there is none.
bool RouteAssembler::RelaxIntoNextEdge(std::size_t i) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  bool any = false;
  for (std::size_t b = 0; b < lanes_[i].size(); ++b) {
    if (exit_cost_[i][b] == kInf) continue;
    for (std::size_t c = 0; c < lanes_[i + 1].size(); ++c)
      if (FindLink(map_, lanes_[i][b], lanes_[i + 1][c]) && exit_cost_[i][b] < entry_cost_[i + 1][c]) {
        entry_cost_[i + 1][c] = exit_cost_[i][b];
        entry_from_[i + 1][c] = static_cast<int>(b);
        any = true;
      }
  }
  return any;
}

void RouteAssembler::Backtrack() {
  entry_.resize(n_);
  exit_.resize(n_);
  const std::vector<double>& last = exit_cost_[n_ - 1];
  int b = static_cast<int>(std::min_element(last.begin(), last.end()) - last.begin());
  for (std::size_t k = n_; k-- > 0;) {
    exit_[k] = b;
    entry_[k] = exit_from_[k][b];
    if (k > 0) b = entry_from_[k][entry_[k]];
  }
}

// Geometry pieces: lane (with blended lane change), then the junction's internal lanes.
void RouteAssembler::BuildPieces() {
  for (std::size_t i = 0; i < n_; ++i) {
    AppendEdgePiece(i);
    if (i + 1 == n_) break;
    AppendJunctionPieces(i);
  }
}

void RouteAssembler::AppendEdgePiece(std::size_t i) {
  const Lane& la = map_.lanes[lanes_[i][entry_[i]]];
  const Lane& lb = map_.lanes[lanes_[i][exit_[i]]];
  if (entry_[i] == exit_[i] || la.length < opt_.lane_change_min)
    Append(pieces_, (entry_[i] == exit_[i] ? la : lb).shape, lanes_[i][exit_[i]]);
  else
    Append(pieces_, BlendLanes(la.shape, lb.shape, opt_.waypoint_spacing), lanes_[i][exit_[i]]);
}

// The link from edge i's exit lane to edge i + 1's entry lane and its internal lanes.
void RouteAssembler::AppendJunctionPieces(std::size_t i) {
  const int from = lanes_[i][exit_[i]], to = lanes_[i + 1][entry_[i + 1]];
  const Connection* link = FindLink(map_, from, to);
  links_.emplace_back(pieces_.size(), link);
  int via = link->via_lane;
  for (int guard = 0; via >= 0 && guard < 8; ++guard) {
    Append(pieces_, map_.lanes[via].shape, via);
    int next = -1;
    for (const Connection& c : map_.lanes[via].out)
      if (c.to_lane == to) next = c.via_lane;
    via = next;
  }
}

// Concatenates the pieces, dropping duplicate joints.
void RouteAssembler::JoinPieces() {
  for (const Piece& p : pieces_) {
    for (std::size_t k = 0; k < p.line.size(); ++k) {
      if (!all_.empty() && (p.line[k] - all_.back()).norm() < 1e-3) continue;
      if (!all_.empty()) seg_lane_.push_back(p.lane);
      all_.push_back(p.line[k]);
    }
    piece_end_s_.push_back(PolylineLength(all_));
  }
  if (all_.size() < 2) Fail("route geometry is empty");
}

// Dense waypoints every `spacing` metres, plus the route's exact end when the last step
// falls short of it.
void RouteAssembler::ResampleWaypoints() {
  const std::vector<double> cum = CumulativeLength(all_);
  route_.length = cum.back();
  int count = std::max(2, static_cast<int>(std::floor(route_.length / opt_.waypoint_spacing)) + 1);
  if (route_.length - (count - 1) * opt_.waypoint_spacing > 0.05 * opt_.waypoint_spacing) ++count;
  std::size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = std::min(route_.length, k * opt_.waypoint_spacing);
    while (seg + 2 < all_.size() && cum[seg + 1] < s) ++seg;
    RouteWaypoint w;
    const Pose2 pose = PoseAtArcLength(all_, s);
    w.position = pose.position();
    w.yaw = pose.yaw;
    w.s = s;
    w.lane = seg_lane_[std::min(seg, seg_lane_.size() - 1)];
    w.speed_limit = map_.lanes[w.lane].speed_limit;
    route_.waypoints.push_back(w);
  }
}

// Stop lines the route crosses (signals and stop signs) at the end of the lane piece.
void RouteAssembler::AddStops() {
  for (const auto& [piece_idx, link] : links_)
    if (link->stop_line >= 0) route_.stops.push_back({link->stop_line, piece_end_s_[piece_idx - 1]});
}

// GNSS targets: at every turn (entry and exit of the junction) and every target_spacing m.
void RouteAssembler::AddTargets() {
  std::vector<GnssTarget> targets;
  AddTarget(targets, 0, RouteCommand::LaneFollow);
  for (std::size_t k = 0; k < links_.size(); ++k) AddJunctionTargets(targets, k);
  AddTarget(targets, route_.length, RouteCommand::LaneFollow);
  std::sort(targets.begin(), targets.end(), [](const GnssTarget& a, const GnssTarget& b) { return a.s < b.s; });
  FillTargetGaps(targets);
}

void RouteAssembler::AddTarget(std::vector<GnssTarget>& targets, double s, RouteCommand cmd) const {
  const Pose2 p = PoseAtArcLength(all_, std::clamp(s, 0.0, route_.length));
  GnssTarget t;
  t.position = p.position();
  t.s = std::clamp(s, 0.0, route_.length);
  t.command = cmd;
  if (map_.geo.valid()) t.geo = map_.geo.ToGeo(t.position);
  targets.push_back(t);
}

// Targets of link k: a turn gets its command at the junction's entry and LaneFollow at its
// exit; going straight through a junction gets Straight at the entry.
void RouteAssembler::AddJunctionTargets(std::vector<GnssTarget>& targets, std::size_t k) const {
  const Connection* link = links_[k].second;
  const std::size_t before = links_[k].first;  // pieces [0, before) precede the junction
  const double s_in = piece_end_s_[before - 1];
  // The junction ends where the next non-internal piece starts.
  std::size_t after = before;
  while (after < pieces_.size() && map_.lanes[pieces_[after].lane].internal) ++after;
  const double s_out = after > 0 ? piece_end_s_[after - 1] : s_in;
  const bool turn = link->dir == TurnDir::Left || link->dir == TurnDir::Right || link->dir == TurnDir::PartLeft ||
                    link->dir == TurnDir::PartRight || link->dir == TurnDir::UTurn;
  if (turn) {
    const RouteCommand cmd =
        (link->dir == TurnDir::Right || link->dir == TurnDir::PartRight) ? RouteCommand::Right : RouteCommand::Left;
    AddTarget(targets, s_in, cmd);
    AddTarget(targets, s_out, RouteCommand::LaneFollow);
  } else if (map_.lanes[link->to_lane].edge >= 0 && link->via_lane >= 0) {
    AddTarget(targets, s_in, RouteCommand::Straight);
  }
}

// Copies the sorted targets into the route, filling gaps longer than the spacing and
// dropping near-duplicates.
void RouteAssembler::FillTargetGaps(const std::vector<GnssTarget>& targets) {
  for (const GnssTarget& t : targets) {
    if (!route_.targets.empty()) {
      const double gap = t.s - route_.targets.back().s;
      if (gap < 1.0) continue;
      const int extra = static_cast<int>(std::ceil(gap / opt_.target_spacing)) - 1;
      const double s0 = route_.targets.back().s;
      for (int j = 1; j <= extra; ++j) {
        const double s = s0 + gap * j / (extra + 1);
        const Pose2 p = PoseAtArcLength(all_, s);
        GnssTarget f;
        f.position = p.position();
        f.s = s;
        if (map_.geo.valid()) f.geo = map_.geo.ToGeo(f.position);
        route_.targets.push_back(f);
      }
    }
    route_.targets.push_back(t);
  }
}

}  // namespace

Route BuildRoute(const RoadMap& map, const std::vector<std::string>& edge_ids, const std::string& name,
                 const RouteBuildOptions& opt, const std::string& source) {
  const std::string where = source.empty() ? map.source_file : source;
  return RouteAssembler(map, edge_ids, name, opt, where).Build();
}

}  // namespace sd
