#include "render/camera/camera_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "render/camera/actor_meshes.hpp"
#include "render/camera/camera_shaders.hpp"
#include "render/camera/gl_api.hpp"
#include "render/camera/gl_context.hpp"
#include "render/camera/gl_program.hpp"
#include "render/camera/scene_lighting.hpp"

namespace sd {
namespace {

constexpr int kSignalTexWidth = 1024;
constexpr int kMaxLights = 8;
constexpr int kVariantLamps = 1, kVariantRain = 2, kVariantClouds = 4;

// Per-instance attributes (locations 6, 7, 8 of the scene program).
struct Instance {
  float pose[4];   // x, y from the scene origin (m), yaw (rad), z (m)
  float size[4];   // length, width, height (m), walk phase (rad)
  float color[4];  // rgb, brake
};

void SetupVertexLayout() {
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, p)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Vertex, n)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Vertex, c)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 2, GL_UNSIGNED_BYTE, stride, reinterpret_cast<void*>(offsetof(Vertex, cls)));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 1, GL_UNSIGNED_SHORT, stride, reinterpret_cast<void*>(offsetof(Vertex, aux)));
}

void SetupInstanceLayout() {
  const auto stride = static_cast<GLsizei>(sizeof(Instance));
  for (int k = 0; k < 3; ++k) {
    glEnableVertexAttribArray(6 + k);
    glVertexAttribPointer(6 + k, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(sizeof(float) * 4 * k));
    glVertexAttribDivisor(6 + k, 1);
  }
}

// A horizontal view wedge: apex, direction, half angle, range.
struct Wedge {
  Vec2 apex;
  Vec2 n_left, n_right;  // outward normals of the two sides
  double range = 100;
  bool Sees(const Vec2& c, double radius) const {
    const Vec2 d = c - apex;
    return d.squaredNorm() <= (range + radius) * (range + radius) && d.dot(n_left) <= radius &&
           d.dot(n_right) <= radius;
  }
  bool SeesBox(const Bounds& b) const {
    const Vec2 cs[4] = {b.min, {b.max.x(), b.min.y()}, b.max, {b.min.x(), b.max.y()}};
    bool out_l = true, out_r = true;
    for (const Vec2& c : cs) {
      out_l = out_l && (c - apex).dot(n_left) > 0;
      out_r = out_r && (c - apex).dot(n_right) > 0;
    }
    if (out_l || out_r) return false;
    const Vec2 q(std::clamp(apex.x(), b.min.x(), b.max.x()), std::clamp(apex.y(), b.min.y(), b.max.y()));
    return (q - apex).squaredNorm() <= range * range;
  }
};

Rgb VehicleColor(std::uint64_t seed, int uid) {
  static constexpr Rgb kPalette[] = {{200, 200, 205}, {30, 30, 34},    {150, 152, 158}, {160, 20, 24},
                                     {20, 50, 120},   {235, 235, 235}, {90, 95, 100},   {40, 90, 60},
                                     {200, 160, 40},  {110, 40, 30},   {70, 110, 170},  {230, 120, 30}};
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(uid) * 0xBF58476D1CE4E5B9ULL + 1;
  z ^= z >> 31;
  z *= 0x94D049BB133111EBULL;
  z ^= z >> 29;
  return kPalette[z % std::size(kPalette)];
}

}  // namespace

struct CameraRenderer::Gl {
  GlContext context;
  std::map<int, std::unique_ptr<GlProgram>> scene_programs, sky_programs;  // by variant bits
  GLuint fbo = 0, color_rb = 0, class_rb = 0, depth_rb = 0;
  GLuint static_vao = 0, static_vbo = 0;
  GLuint car_vao = 0, car_vbo = 0, ped_vao = 0, ped_vbo = 0, inst_vbo = 0, sky_vao = 0;
  GLuint signal_tex = 0;
  GLsizei car_vertices = 0, ped_vertices = 0;
  std::size_t car_tris = 0, ped_tris = 0;
  std::size_t inst_capacity = 0;
  int signal_rows = 1;
  std::vector<std::uint8_t> signal_states;
  std::vector<Instance> instances;
  std::vector<std::pair<double, int>> visible;  // (squared distance, tile)
  std::vector<int> visible_count, order;
  std::vector<GLint> firsts;
  std::vector<GLsizei> counts;
  std::vector<std::uint8_t> depth_scratch;
  std::vector<float> depth_raw;

  ~Gl() {
    context.MakeCurrent();
    GLuint bufs[] = {static_vbo, car_vbo, ped_vbo, inst_vbo};
    glDeleteBuffers(4, bufs);
    GLuint vaos[] = {static_vao, car_vao, ped_vao, sky_vao};
    glDeleteVertexArrays(4, vaos);
    GLuint rbs[] = {color_rb, class_rb, depth_rb};
    glDeleteRenderbuffers(3, rbs);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &signal_tex);
    scene_programs.clear();
    sky_programs.clear();
  }
};

CameraRenderer::CameraRenderer(const RoadMap& map, CameraConfig config)
    : config_(std::move(config)), scene_(BuildStaticScene(map, config_)), gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  g.context.MakeCurrent();
  Program(false, 0);  // compile the clear-weather variants now (the first frame stays quick)
  Program(true, 0);

  const int n = static_cast<int>(config_.rig.cameras.size());
  const int w = config_.rig.cameras.front().width, h = config_.rig.cameras.front().height;
  glGenFramebuffers(1, &g.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  GLuint rbs[3];
  glGenRenderbuffers(3, rbs);
  g.color_rb = rbs[0];
  g.class_rb = rbs[1];
  g.depth_rb = rbs[2];
  glBindRenderbuffer(GL_RENDERBUFFER, g.color_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h * n);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.color_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, g.class_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_R8UI, w, h * n);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, g.class_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, g.depth_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h * n);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth_rb);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("camera renderer: framebuffer incomplete");

  // Static scene.
  glGenVertexArrays(1, &g.static_vao);
  glBindVertexArray(g.static_vao);
  glGenBuffers(1, &g.static_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.static_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene_.vertices.size() * sizeof(Vertex)),
               scene_.vertices.data(), GL_STATIC_DRAW);
  SetupVertexLayout();
  // Actor meshes share one instance buffer.
  glGenBuffers(1, &g.inst_vbo);
  auto make_mesh = [&](const std::vector<Vertex>& mesh, GLuint& vao, GLuint& vbo) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(Vertex)), mesh.data(), GL_STATIC_DRAW);
    SetupVertexLayout();
    glBindBuffer(GL_ARRAY_BUFFER, g.inst_vbo);
    SetupInstanceLayout();
  };
  const std::vector<Vertex> car = VehicleMesh(config_.detail), ped = PedestrianMesh(config_.detail);
  make_mesh(car, g.car_vao, g.car_vbo);
  make_mesh(ped, g.ped_vao, g.ped_vbo);
  g.car_vertices = static_cast<GLsizei>(car.size());
  g.ped_vertices = static_cast<GLsizei>(ped.size());
  g.car_tris = car.size() / 3;
  g.ped_tris = ped.size() / 3;
  glGenVertexArrays(1, &g.sky_vao);

  // Signal states: one texel per stop line (0 none, 1 green, 2 yellow, 3 red).
  g.signal_rows = std::max<int>(1, static_cast<int>((map.stop_lines.size() + kSignalTexWidth - 1) / kSignalTexWidth));
  g.signal_states.assign(static_cast<std::size_t>(g.signal_rows) * kSignalTexWidth, 0);
  glGenTextures(1, &g.signal_tex);
  glBindTexture(GL_TEXTURE_2D, g.signal_tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8UI, kSignalTexWidth, g.signal_rows, 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
               g.signal_states.data());
  stats_.scene_triangles = scene_.triangles();
  stats_.submitted_triangles.assign(n, 0);
}

CameraRenderer::~CameraRenderer() = default;

GlProgram& CameraRenderer::Program(bool sky, int variant) {
  auto& programs = sky ? gl_->sky_programs : gl_->scene_programs;
  auto it = programs.find(variant);
  if (it != programs.end()) return *it->second;
  std::string defines = "#version 330 core\n";
  if (sky && (variant & kVariantClouds)) defines += "#define CLOUDS 1\n";
  if (!sky && (variant & kVariantLamps)) defines += "#define LAMPS 1\n";
  if (!sky && (variant & kVariantRain)) defines += "#define RAIN 1\n";
  auto program = sky ? std::make_unique<GlProgram>(defines + kSkyVertexShader, defines + kSkyFragmentShader)
                     : std::make_unique<GlProgram>(defines + kSceneVertexShader, defines + kSceneFragmentShader);
  return *programs.emplace(variant, std::move(program)).first->second;
}

const std::string& CameraRenderer::gl_version() const { return gl_->context.version(); }

void CameraRenderer::Render(const WorldState& world, CameraImages& out) {
  Gl& g = *gl_;
  g.context.MakeCurrent();
  const auto& cams = config_.rig.cameras;
  const int n = static_cast<int>(cams.size());
  const int w = cams.front().width, h = cams.front().height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h * n;
  if (out.count != n || out.width != w || out.height != h || out.rgb.size() != pixels * 3) {
    out.count = n;
    out.width = w;
    out.height = h;
    out.rgb.assign(pixels * 3, 0);
  }
  if (config_.depth && out.depth.size() != pixels) out.depth.assign(pixels, 0.f);
  if (config_.semantic && out.semantic.size() != pixels) out.semantic.assign(pixels, 0);
  out.tick = world.tick;

  const SceneLighting light = LightingFor(world.weather);
  const Vec2 o = scene_.origin;
  const Pose2& ego = world.ego.pose;
  const double range = DrawDistance(config_), detail_range = DetailDistance(config_);
  const double near = config_.near_plane, far = range + 20.0;

  // Signal states.
  bool changed = false;
  for (std::size_t k = 0; k < world.stop_lines.size() && k < g.signal_states.size(); ++k) {
    const auto v = static_cast<std::uint8_t>(world.stop_lines[k]);
    if (g.signal_states[k] != v) {
      g.signal_states[k] = v;
      changed = true;
    }
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, g.signal_tex);
  if (changed) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kSignalTexWidth, g.signal_rows, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                    g.signal_states.data());
  }

  // Camera poses and view wedges.
  struct View {
    Eigen::Matrix3d rot;  // camera frame -> map frame
    Eigen::Vector3d pos;  // map frame
    Wedge wedge;
    Eigen::Matrix4f vp;  // scene-origin-relative map frame -> clip
  };
  std::vector<View> views(n);
  const double cy = std::cos(ego.yaw), sy = std::sin(ego.yaw);
  Eigen::Matrix3d ego_rot;
  ego_rot << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  for (int k = 0; k < n; ++k) {
    const CameraSpec& c = cams[k];
    const Eigen::Matrix4d t = c.CameraToEgo();
    View& v = views[k];
    v.rot = ego_rot * t.block<3, 3>(0, 0);
    v.pos = Eigen::Vector3d(ego.x, ego.y, 0) + ego_rot * t.block<3, 1>(0, 3);
    // Horizontal half angle of the frustum (from its corner rays).
    const Eigen::Matrix3d kinv = c.Intrinsics().inverse();
    double half = 0;
    const double yaw_c = std::atan2(v.rot(1, 2), v.rot(0, 2));
    for (double u : {0.0, static_cast<double>(c.width)})
      for (double r : {0.0, static_cast<double>(c.height)}) {
        const Eigen::Vector3d ray = v.rot * (kinv * Eigen::Vector3d(u, r, 1));
        const Vec2 hor(ray.x(), ray.y());
        const double along = hor.dot(Vec2(std::cos(yaw_c), std::sin(yaw_c)));
        half = along <= 1e-6
                   ? kPi / 2 - 0.01
                   : std::max(half, std::abs(std::atan2(hor.dot(Vec2(-std::sin(yaw_c), std::cos(yaw_c))), along)));
      }
    half = std::min(half + 2.0 * kPi / 180.0, kPi / 2 - 0.01);
    v.wedge.apex = Vec2(v.pos.x(), v.pos.y());
    v.wedge.n_left = Vec2(std::cos(yaw_c + half + kPi / 2), std::sin(yaw_c + half + kPi / 2));
    v.wedge.n_right = Vec2(std::cos(yaw_c - half - kPi / 2), std::sin(yaw_c - half - kPi / 2));
    v.wedge.range = range;
    // View-projection in double, then float.
    const Eigen::Matrix3d k_m = c.Intrinsics();
    const double A = (far + near) / (far - near), B = -2.0 * far * near / (far - near);
    Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
    proj(0, 0) = 2.0 * k_m(0, 0) / c.width;
    proj(0, 2) = 2.0 * k_m(0, 2) / c.width - 1.0;
    proj(1, 1) = 2.0 * k_m(1, 1) / c.height;
    proj(1, 2) = 2.0 * k_m(1, 2) / c.height - 1.0;
    proj(2, 2) = A;
    proj(2, 3) = B;
    proj(3, 2) = 1.0;
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<3, 3>(0, 0) = v.rot.transpose();
    view.block<3, 1>(0, 3) = v.rot.transpose() * (Eigen::Vector3d(o.x(), o.y(), 0) - v.pos);
    v.vp = (proj * view).cast<float>();
  }

  // Instances per camera (culled to each wedge): vehicles then pedestrians.
  g.instances.clear();
  std::vector<std::array<int, 4>> ranges(n);  // car first, car count, ped first, ped count
  const double t_s = world.time();
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < n; ++k) {
      ranges[k][pass * 2] = static_cast<int>(g.instances.size());
      for (const Actor& a : world.actors) {
        const bool vehicle = a.kind == ActorKind::Vehicle;
        if (vehicle != (pass == 0)) continue;
        const double radius = vehicle ? 0.5 * std::hypot(a.length, a.width) : 1.0;
        if (!views[k].wedge.Sees(a.center, radius)) continue;
        Instance in{};
        in.pose[0] = static_cast<float>(a.center.x() - o.x());
        in.pose[1] = static_cast<float>(a.center.y() - o.y());
        in.pose[2] = static_cast<float>(a.yaw);
        in.pose[3] = 0;
        const Rgb col = VehicleColor(config_.scenery_seed + (vehicle ? 0 : 99), a.uid);
        if (vehicle) {
          in.size[0] = static_cast<float>(a.length);
          in.size[1] = static_cast<float>(a.width);
          in.size[2] = a.length > 6.5 ? 3.0f : 1.5f;
        } else {
          in.size[3] = static_cast<float>(2.0 * kPi * (a.speed * t_s / 1.4) + a.uid * 0.77);
          if (a.speed < 0.05) in.size[3] = 0;
        }
        for (int c = 0; c < 3; ++c) in.color[c] = col[c] / 255.0f;
        in.color[3] = a.braking ? 1.0f : 0.0f;
        g.instances.push_back(in);
      }
      ranges[k][pass * 2 + 1] = static_cast<int>(g.instances.size()) - ranges[k][pass * 2];
    }
  glBindBuffer(GL_ARRAY_BUFFER, g.inst_vbo);
  const std::size_t bytes = std::max<std::size_t>(1, g.instances.size()) * sizeof(Instance);
  if (bytes > g.inst_capacity) {
    g.inst_capacity = std::max(bytes, 2 * g.inst_capacity);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.inst_capacity), nullptr, GL_STREAM_DRAW);
  }
  if (!g.instances.empty())
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.instances.size() * sizeof(Instance)),
                    g.instances.data());

  // Street lights nearest the ego.
  std::vector<std::pair<double, int>> near_lights;
  if (light.lamps > 0.01) {
    for (int i = 0; i < static_cast<int>(scene_.street_lights.size()); ++i) {
      const double d = Vec2(scene_.street_lights[i].x() - ego.x, scene_.street_lights[i].y() - ego.y).squaredNorm();
      if (d < 70.0 * 70.0) near_lights.emplace_back(d, i);
    }
    std::sort(near_lights.begin(), near_lights.end());
    if (near_lights.size() > kMaxLights) near_lights.resize(kMaxLights);
  }
  std::array<float, 3 * kMaxLights> lights{};
  for (std::size_t i = 0; i < near_lights.size(); ++i) {
    const Eigen::Vector3d& p = scene_.street_lights[near_lights[i].second];
    lights[3 * i] = static_cast<float>(p.x() - o.x());
    lights[3 * i + 1] = static_cast<float>(p.y() - o.y());
    lights[3 * i + 2] = static_cast<float>(p.z());
  }

  // Frame setup.
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(config_.semantic ? 2 : 1, bufs);
  glViewport(0, 0, w, h * n);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);

  const int scene_variant = (light.lamps > 0.01f ? kVariantLamps : 0) | (light.rain > 0.02f ? kVariantRain : 0);
  GlProgram& sp = Program(false, scene_variant);
  GlProgram& sk = Program(true, light.cloudiness > 0.1f ? kVariantClouds : 0);
  sp.Use();
  auto v3 = [](int loc, const Eigen::Vector3f& v) { glUniform3f(loc, v.x(), v.y(), v.z()); };
  v3(sp.Uniform("u_sun_dir"), light.sun_dir);
  v3(sp.Uniform("u_sun_color"), light.sun_color);
  v3(sp.Uniform("u_ambient"), light.ambient);
  v3(sp.Uniform("u_fog_color"), light.fog_color);
  v3(sp.Uniform("u_sky_zenith"), light.sky_zenith);
  v3(sp.Uniform("u_sky_horizon"), light.sky_horizon);
  glUniform1f(sp.Uniform("u_fog_density"), light.fog_density);
  glUniform1f(sp.Uniform("u_wet"), light.wetness);
  glUniform1f(sp.Uniform("u_rain"), light.rain);
  glUniform1f(sp.Uniform("u_lamps"), light.lamps);
  glUniform1f(sp.Uniform("u_time"), static_cast<float>(t_s));
  glUniform1i(sp.Uniform("u_signals"), 0);
  const Vec2 head = ego.position() + ego.forward() * (0.5 * world.ego.length);
  glUniform3f(sp.Uniform("u_ego_pos"), static_cast<float>(head.x() - o.x()), static_cast<float>(head.y() - o.y()),
              0.7f);
  const Eigen::Vector3f fwd =
      Eigen::Vector3f(static_cast<float>(std::cos(ego.yaw)), static_cast<float>(std::sin(ego.yaw)), -0.08f)
          .normalized();
  v3(sp.Uniform("u_ego_fwd"), fwd);
  glUniform1i(sp.Uniform("u_num_lights"), static_cast<int>(near_lights.size()));
  glUniform3fv(sp.Uniform("u_lights"), kMaxLights, lights.data());

  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);  // the flipped projection mirrors the winding
  for (int k = 0; k < n; ++k) {
    const View& v = views[k];
    glViewport(0, k * h, w, h);
    sp.Use();
    glUniformMatrix4fv(sp.Uniform("u_vp"), 1, GL_FALSE, v.vp.data());
    glUniform3f(sp.Uniform("u_cam"), static_cast<float>(v.pos.x() - o.x()), static_cast<float>(v.pos.y() - o.y()),
                static_cast<float>(v.pos.z()));
    // Static tiles in view.
    g.visible.clear();
    std::size_t tris = 0;
    for (int i = 0; i < static_cast<int>(scene_.tiles.size()); ++i) {
      const SceneTile& t = scene_.tiles[i];
      if (!v.wedge.SeesBox(t.bounds)) continue;
      const Vec2 q(std::clamp(v.wedge.apex.x(), t.bounds.min.x(), t.bounds.max.x()),
                   std::clamp(v.wedge.apex.y(), t.bounds.min.y(), t.bounds.max.y()));
      const double d2 = (q - v.wedge.apex).squaredNorm();
      const int count = t.base_count + (d2 <= detail_range * detail_range ? t.detail_count : 0);
      if (count == 0) continue;
      g.visible.emplace_back(d2, i);
      g.visible_count.push_back(count);
    }
    // Front to back (early depth rejection).
    g.order.resize(g.visible.size());
    for (std::size_t i = 0; i < g.order.size(); ++i) g.order[i] = static_cast<int>(i);
    std::sort(g.order.begin(), g.order.end(), [&](int a, int b) { return g.visible[a] < g.visible[b]; });
    g.firsts.clear();
    g.counts.clear();
    for (int i : g.order) {
      g.firsts.push_back(scene_.tiles[g.visible[i].second].first);
      g.counts.push_back(g.visible_count[i]);
      tris += static_cast<std::size_t>(g.visible_count[i]) / 3;
    }
    g.visible_count.clear();
    glUniform1i(sp.Uniform("u_mode"), 0);
    glBindVertexArray(g.static_vao);
    if (!g.firsts.empty())
      glMultiDrawArrays(GL_TRIANGLES, g.firsts.data(), g.counts.data(), static_cast<GLsizei>(g.firsts.size()));
    // Actors.
    const auto& r = ranges[k];
    if (r[1] > 0) {
      glUniform1i(sp.Uniform("u_mode"), 1);
      glBindVertexArray(g.car_vao);
      glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, g.car_vertices, r[1], static_cast<GLuint>(r[0]));
      tris += g.car_tris * r[1];
    }
    if (r[3] > 0) {
      glUniform1i(sp.Uniform("u_mode"), 2);
      glBindVertexArray(g.ped_vao);
      glDrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, g.ped_vertices, r[3], static_cast<GLuint>(r[2]));
      tris += g.ped_tris * r[3];
    }
    stats_.submitted_triangles[k] = tris;
    // Sky where nothing was drawn.
    glDisable(GL_CULL_FACE);
    sk.Use();
    const CameraSpec& c = cams[k];
    const Eigen::Matrix3d km = c.Intrinsics();
    glUniform4f(sk.Uniform("u_viewport"), 0.0f, static_cast<float>(k * h), static_cast<float>(w),
                static_cast<float>(h));
    glUniform4f(sk.Uniform("u_intr"), static_cast<float>(km(0, 0)), static_cast<float>(km(1, 1)),
                static_cast<float>(km(0, 2)), static_cast<float>(km(1, 2)));
    const Eigen::Matrix3f rot = v.rot.cast<float>();
    glUniformMatrix3fv(sk.Uniform("u_cam_rot"), 1, GL_FALSE, rot.data());
    v3(sk.Uniform("u_sun_dir"), light.sun_dir);
    v3(sk.Uniform("u_sun_color"), light.sun_color * (1.0f - 0.9f * light.cloudiness));
    v3(sk.Uniform("u_sky_zenith"), light.sky_zenith);
    v3(sk.Uniform("u_sky_horizon"), light.sky_horizon);
    v3(sk.Uniform("u_fog_color"), light.fog_color);
    v3(sk.Uniform("u_ground"), Eigen::Vector3f(0.3f, 0.42f, 0.2f).cwiseProduct(light.ambient + light.sun_color * 0.5f));
    glUniform1f(sk.Uniform("u_cloud"), light.cloudiness);
    glUniform1f(sk.Uniform("u_rain"), light.rain);
    glUniform1f(sk.Uniform("u_time"), static_cast<float>(t_s));
    glBindVertexArray(g.sky_vao);
    glDepthMask(GL_FALSE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
  }

  // Read back: rows come out top-down and cameras stacked, i.e. (n, h, w, 3).
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h * n, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data());
  if (config_.semantic) {
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h * n, GL_RED_INTEGER, GL_UNSIGNED_BYTE, out.semantic.data());
  }
  if (config_.depth) {
    glReadPixels(0, 0, w, h * n, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth.data());
    const double A = (far + near) / (far - near), B = -2.0 * far * near / (far - near);
    for (float& d : out.depth) {
      if (d >= 1.0f) {
        d = std::numeric_limits<float>::infinity();
        continue;
      }
      const double ndc = 2.0 * d - 1.0;
      d = static_cast<float>(B / (ndc - A));
    }
  }
}

}  // namespace sd
