#include "render/bev/bev_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <unordered_map>

#include "render/bev/convex_fill.hpp"

namespace sd {
namespace {

constexpr int kShift = 3;  // fractional bits for OpenCV drawing

int Restrictiveness(SignalState s) {
  switch (s) {
    case SignalState::Red:
      return 3;
    case SignalState::Yellow:
      return 2;
    case SignalState::Green:
      return 1;
    default:
      return 0;
  }
}

}  // namespace

BevRasterizer::BevRasterizer(const RoadMap& map, BevSpec spec) : map_(map), spec_(spec), tiles_(map, spec) {
  ring_.Resize(spec_.history_depth());
  buffer_.assign(static_cast<std::size_t>(bev::kNumPlanes) * spec_.plane_size(), 0);

  // Signal stop lines grouped by the lane they leave (one drawn line per lane).
  std::unordered_map<int, int> group_of_lane;
  Bounds b;
  bool any = false;
  for (int k = 0; k < static_cast<int>(map.stop_lines.size()); ++k) {
    const StopLine& sl = map.stop_lines[k];
    if (sl.control != LinkControl::Signal) continue;
    auto [it, inserted] = group_of_lane.emplace(sl.from_lane, static_cast<int>(groups_.size()));
    if (inserted) groups_.emplace_back();
    groups_[it->second].push_back(k);
    const Vec2 c = sl.center();
    if (!any) {
      b.min = b.max = c;
      any = true;
    } else {
      b.min = b.min.cwiseMin(c);
      b.max = b.max.cwiseMax(c);
    }
  }
  if (any) {
    signal_grid_ = TileGrid(b, std::max(16.0, spec_.light_distance));
    for (int g = 0; g < static_cast<int>(groups_.size()); ++g)
      for (int k : groups_[g]) {
        const Vec2 c = map.stop_lines[k].center();
        Bounds p;
        p.min = p.max = c;
        signal_grid_.Add(g, p);
      }
    signal_grid_.Finalize();
  }
}

void BevRasterizer::Reset() {
  ring_.Clear();
  ++generation_;
}

void BevRasterizer::Observe(const TickContext& ctx) {
  if (!ctx.world) throw std::invalid_argument("BevRasterizer::Observe: ctx.world is null");
  const WorldState& world = *ctx.world;
  if (!ring_.empty()) {
    const std::int64_t last = ring_.Newest().tick;
    if (world.tick == last) return;  // already observed (shared by several sources)
    if (world.tick < last) Reset();  // a new episode without Reset
  }
  ++generation_;
  Snapshot& snap = ring_.Push();
  snap.tick = world.tick;
  snap.vehicles.clear();
  snap.pedestrians.clear();
  snap.lights.clear();
  snap.has_zone = false;

  const Vec2 ego = world.ego.pose.position();
  const double r2 = spec_.object_range * spec_.object_range;
  for (const Actor& a : world.actors) {
    if ((a.center - ego).squaredNorm() > r2) continue;
    Box box{a.center, std::cos(a.yaw), std::sin(a.yaw), 0.5 * a.length, 0.5 * a.width};
    if (a.kind == ActorKind::Vehicle) {
      snap.vehicles.push_back(box);
    } else {
      box.hl = std::max(box.hl * spec_.pedestrian_scale, spec_.pedestrian_min_half_extent);
      box.hw = std::max(box.hw * spec_.pedestrian_scale, spec_.pedestrian_min_half_extent);
      snap.pedestrians.push_back(box);
    }
  }
  ComputeLights(ctx, snap);

  const int sign = ctx.next_stop_sign;
  if (sign >= 0 && sign < static_cast<int>(map_.stop_lines.size())) {
    const StopLine& sl = map_.stop_lines[sign];
    const Vec2 back = spec_.stop_zone_length * Vec2(std::cos(sl.heading), std::sin(sl.heading));
    snap.zone = {sl.left, sl.right, sl.right - back, sl.left - back};
    snap.has_zone = true;
  }
  snap.red_affected = ComputeRedAffected(ctx);
}

void BevRasterizer::ComputeLights(const TickContext& ctx, Snapshot& snap) {
  if (signal_grid_.empty()) return;
  const WorldState& world = *ctx.world;
  const Vec2 ego = world.ego.pose.position();
  const double d = spec_.light_distance;
  Bounds q;
  q.min = ego - Vec2(d, d);
  q.max = ego + Vec2(d, d);
  signal_grid_.Query(q, scratch_);
  auto state_of = [&](int k) {
    return k < static_cast<int>(world.stop_lines.size()) ? world.stop_lines[k] : SignalState::None;
  };
  auto on_route = [&](int k) {
    if (!ctx.route) return false;
    for (const RouteStop& rs : ctx.route->stops)
      if (rs.stop_line == k) return true;
    return false;
  };
  for (int g : scratch_) {
    const std::vector<int>& members = groups_[g];
    bool near = false;
    for (int k : members)
      if ((map_.stop_lines[k].center() - ego).squaredNorm() <= d * d) near = true;
    if (!near) continue;
    int chosen = -1;
    for (int k : members)
      if (on_route(k)) {
        chosen = k;
        break;
      }
    if (chosen < 0) {
      for (int k : members)
        if (chosen < 0 || Restrictiveness(state_of(k)) > Restrictiveness(state_of(chosen))) chosen = k;
    }
    std::uint8_t value = 0;
    switch (state_of(chosen)) {
      case SignalState::Green:
        value = spec_.light_green;
        break;
      case SignalState::Yellow:
        value = spec_.light_yellow;
        break;
      case SignalState::Red:
        value = spec_.light_red;
        break;
      default:
        continue;  // None: not drawn
    }
    const StopLine& sl = map_.stop_lines[chosen];
    snap.lights.push_back({sl.left, sl.right, value});
  }
}

bool BevRasterizer::ComputeRedAffected(const TickContext& ctx) const {
  if (!ctx.route || ctx.route->waypoints.empty()) return false;
  const Route& route = *ctx.route;
  const WorldState& world = *ctx.world;
  const int n = static_cast<int>(route.waypoints.size());
  const RouteWaypoint& wp = route.waypoints[std::clamp(ctx.route_index, 0, n - 1)];
  // Arc length of the ego centre along the route (the waypoint's s plus the projection).
  const Vec2 rel = world.ego.pose.position() - wp.position;
  const double s_ego = wp.s + rel.x() * std::cos(wp.yaw) + rel.y() * std::sin(wp.yaw);
  for (const RouteStop& rs : route.stops) {
    if (rs.s <= s_ego) continue;  // crossed already
    if (rs.stop_line < 0 || rs.stop_line >= static_cast<int>(map_.stop_lines.size())) continue;
    if (map_.stop_lines[rs.stop_line].control != LinkControl::Signal) continue;
    if (rs.s - s_ego > spec_.red_light_distance) return false;
    const SignalState st =
        rs.stop_line < static_cast<int>(world.stop_lines.size()) ? world.stop_lines[rs.stop_line] : SignalState::None;
    return st == SignalState::Red || st == SignalState::Yellow;
  }
  return false;
}

const BevRasterizer::Snapshot* BevRasterizer::SlotSnapshot(int slot) const {
  return ring_.Back(-spec_.history[slot] - 1);
}

bool BevRasterizer::RedLightAffected(int slot) const {
  const Snapshot* s = SlotSnapshot(slot);
  return s && s->red_affected;
}

void BevRasterizer::Render(const TickContext& ctx, std::uint8_t* out) {
  if (!ctx.world) throw std::invalid_argument("BevRasterizer::Render: ctx.world is null");
  const int w = spec_.width, h = spec_.height;
  const std::size_t P = static_cast<std::size_t>(w) * h;
  const Pose2& ego = ctx.world->ego.pose;
  const BevFrame frame(spec_, ego);

  // Static planes (also clear them).
  tiles_.Render(ego, out + bev::kRoad * P, out + bev::kLane * P);
  std::memset(out + bev::kRoute * P, 0, P);
  std::memset(out + bev::kVehicles * P, 0, P * (bev::kNumPlanes - bev::kVehicles));

  // Route: the next route_points dense waypoints.
  if (ctx.route && !ctx.route->waypoints.empty()) {
    const auto& wps = ctx.route->waypoints;
    const int n = static_cast<int>(wps.size());
    const int first = std::clamp(ctx.route_index, 0, n - 1);
    const int last = std::min(n, first + spec_.route_points);
    route_px_.clear();
    for (int k = first; k < last; ++k) route_px_.push_back(frame.ToPixel(wps[k].position));
    // Straight runs need 2 points, not one per metre: simplify to within 0.25 px first.
    if (route_px_.size() >= 3)
      cv::approxPolyDP(route_px_, route_simple_, 0.25, false);
    else
      route_simple_ = route_px_;
    pts_.clear();
    const float kf = static_cast<float>(1 << kShift);
    for (const cv::Point2f& q : route_simple_) pts_.emplace_back(cvRound(q.x * kf), cvRound(q.y * kf));
    if (pts_.size() >= 2) {
      cv::Mat m(h, w, CV_8UC1, out + bev::kRoute * P);
      const cv::Point* data = pts_.data();
      const int count = static_cast<int>(pts_.size());
      cv::polylines(m, &data, &count, 1, false, cv::Scalar(255), spec_.route_width_px, cv::LINE_8, kShift);
    }
  }

  // Dynamic planes, past snapshots drawn in the current ego frame.
  const float margin = 4.0f * static_cast<float>(spec_.pixels_per_meter);  // px, culling slack
  auto draw_boxes = [&](std::uint8_t* m, const std::vector<Box>& boxes) {
    cv::Point2f p[4];
    for (const Box& b : boxes) {
      const cv::Point2f c = frame.ToPixel(b.center);
      const float r = margin + static_cast<float>((b.hl + b.hw) * spec_.pixels_per_meter);
      if (c.x < -r || c.y < -r || c.x > w + r || c.y > h + r) continue;
      const Vec2 f(b.c * b.hl, b.s * b.hl), l(-b.s * b.hw, b.c * b.hw);
      p[0] = frame.ToPixel(b.center + f + l);
      p[1] = frame.ToPixel(b.center - f + l);
      p[2] = frame.ToPixel(b.center - f - l);
      p[3] = frame.ToPixel(b.center + f - l);
      FillConvex(m, w, h, p, 4, 255);
    }
  };
  const float line_px = static_cast<float>(spec_.stop_line_width_px);
  for (int k = 0; k < bev::kHistory; ++k) {
    const Snapshot* s = SlotSnapshot(k);
    if (!s) continue;
    draw_boxes(out + (bev::kVehicles + k) * P, s->vehicles);
    draw_boxes(out + (bev::kPedestrians + k) * P, s->pedestrians);
    std::uint8_t* stop = out + (bev::kStopLines + k) * P;
    for (const Line& ln : s->lights)
      FillBand(stop, w, h, frame.ToPixel(ln.left), frame.ToPixel(ln.right), line_px, ln.value);
    if (s->has_zone) {
      cv::Point2f p[4];
      for (int c = 0; c < 4; ++c) p[c] = frame.ToPixel(s->zone[c]);
      FillConvex(stop, w, h, p, 4, spec_.stop_zone_value);
    }
  }
}

const std::uint8_t* BevRasterizer::Planes(const TickContext& ctx) {
  if (!ctx.world) throw std::invalid_argument("BevRasterizer::Planes: ctx.world is null");
  const Pose2& pose = ctx.world->ego.pose;
  if (cached_ && cache_generation_ == generation_ && cache_tick_ == ctx.world->tick && cache_route_ == ctx.route &&
      cache_route_index_ == ctx.route_index && cache_pose_.x == pose.x && cache_pose_.y == pose.y &&
      cache_pose_.yaw == pose.yaw)
    return buffer_.data();
  Render(ctx, buffer_.data());
  cached_ = true;
  cache_generation_ = generation_;
  cache_tick_ = ctx.world->tick;
  cache_route_ = ctx.route;
  cache_route_index_ = ctx.route_index;
  cache_pose_ = pose;
  return buffer_.data();
}

}  // namespace sd
