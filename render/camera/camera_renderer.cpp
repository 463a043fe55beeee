#include "render/camera/camera_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>

#include "render/camera/actor_meshes.hpp"
#include "render/camera/camera_shaders.hpp"
#include "render/camera/camera_view.hpp"
#include "render/camera/gl_api.hpp"
#include "render/camera/gl_context.hpp"
#include "render/camera/gl_program.hpp"
#include "render/camera/scene_lighting.hpp"

namespace sd {
namespace {

constexpr int kSignalTexWidth = 1024;
constexpr int kMaxLights = 8;
// m beyond the draw distance whose chunks are kept resident (the cameras sit up to ~2 m from
// the ego's centre, and a tile's bounds may reach past its chunk).
constexpr double kChunkRangeSlack = 16.0;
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

// An actor mesh in its own VAO and VBO, instanced from the shared instance buffer `inst_vbo`.
void UploadActorMesh(const std::vector<Vertex>& mesh, GLuint inst_vbo, GLuint& vao, GLuint& vbo) {
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(Vertex)), mesh.data(), GL_STATIC_DRAW);
  SetupVertexLayout();
  glBindBuffer(GL_ARRAY_BUFFER, inst_vbo);
  SetupInstanceLayout();
}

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

// The instance of actor `a`: pose from the scene origin `o`, box size (vehicles) or walk phase
// at time t_s seconds (pedestrians), colour from the scenery seed, brake lights.
Instance ActorInstance(const Actor& a, bool vehicle, const Vec2& o, std::uint64_t scenery_seed, double t_s) {
  Instance in{};
  in.pose[0] = static_cast<float>(a.center.x() - o.x());
  in.pose[1] = static_cast<float>(a.center.y() - o.y());
  in.pose[2] = static_cast<float>(a.yaw);
  in.pose[3] = 0;
  const Rgb col = VehicleColor(scenery_seed + (vehicle ? 0 : 99), a.uid);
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
  return in;
}

void SetVec3(int loc, const Eigen::Vector3f& v) { glUniform3f(loc, v.x(), v.y(), v.z()); }

}  // namespace

struct CameraRenderer::Gl {
  GlContext context;
  std::map<int, std::unique_ptr<GlProgram>> scene_programs, sky_programs;  // by variant bits
  GLuint fbo = 0, color_rb = 0, class_rb = 0, depth_rb = 0;
  struct ChunkBuffers {
    GLuint vao = 0, vbo = 0;
  };
  std::unordered_map<std::uint64_t, ChunkBuffers> chunk_buffers;  // by SceneChunk::id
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
    for (const auto& [id, b] : chunk_buffers) FreeChunk(b);
    GLuint bufs[] = {car_vbo, ped_vbo, inst_vbo};
    glDeleteBuffers(3, bufs);
    GLuint vaos[] = {car_vao, ped_vao, sky_vao};
    glDeleteVertexArrays(3, vaos);
    GLuint rbs[] = {color_rb, class_rb, depth_rb};
    glDeleteRenderbuffers(3, rbs);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &signal_tex);
    scene_programs.clear();
    sky_programs.clear();
  }

  // The framebuffer: colour (RGBA8), class (R8UI) and depth renderbuffers of width x height px.
  void CreateFramebuffer(int width, int height) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    GLuint rbs[3];
    glGenRenderbuffers(3, rbs);
    color_rb = rbs[0];
    class_rb = rbs[1];
    depth_rb = rbs[2];
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, class_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R8UI, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, class_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("camera renderer: framebuffer incomplete");
  }

  // A chunk's static geometry in its own VAO and VBO.
  void UploadChunk(const SceneChunk& chunk) {
    ChunkBuffers b;
    glGenVertexArrays(1, &b.vao);
    glBindVertexArray(b.vao);
    glGenBuffers(1, &b.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(chunk.scene.vertices.size() * sizeof(Vertex)),
                 chunk.scene.vertices.data(), GL_STATIC_DRAW);
    SetupVertexLayout();
    chunk_buffers[chunk.id] = b;
  }

  static void FreeChunk(const ChunkBuffers& b) {
    glDeleteBuffers(1, &b.vbo);
    glDeleteVertexArrays(1, &b.vao);
  }

  // The actor meshes (sharing one instance buffer) and the sky's VAO.
  void UploadMeshes(DetailLevel detail) {
    glGenBuffers(1, &inst_vbo);
    const std::vector<Vertex> car = VehicleMesh(detail), ped = PedestrianMesh(detail);
    UploadActorMesh(car, inst_vbo, car_vao, car_vbo);
    UploadActorMesh(ped, inst_vbo, ped_vao, ped_vbo);
    car_vertices = static_cast<GLsizei>(car.size());
    ped_vertices = static_cast<GLsizei>(ped.size());
    car_tris = car.size() / 3;
    ped_tris = ped.size() / 3;
    glGenVertexArrays(1, &sky_vao);
  }

  // Signal states: one texel per stop line (0 none, 1 green, 2 yellow, 3 red).
  void CreateSignalTexture(std::size_t stop_lines) {
    signal_rows = std::max<int>(1, static_cast<int>((stop_lines + kSignalTexWidth - 1) / kSignalTexWidth));
    signal_states.assign(static_cast<std::size_t>(signal_rows) * kSignalTexWidth, 0);
    glGenTextures(1, &signal_tex);
    glBindTexture(GL_TEXTURE_2D, signal_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8UI, kSignalTexWidth, signal_rows, 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                 signal_states.data());
  }
};

// What the steps of one Render call share.
struct CameraRenderer::Frame {
  SceneLighting light;
  double range = 0, detail_range = 0;      // m, draw distance and detail distance
  double near = 0, far = 0;                // m, depth planes
  double t_s = 0;                          // s, the world's time
  std::vector<CameraView> views;           // per camera
  std::vector<std::array<int, 4>> ranges;  // per camera: car first, car count, ped first, ped count
  std::vector<const SceneChunk*> chunks;   // resident chunks within the draw distance, nearest first
  std::vector<std::pair<double, Eigen::Vector3d>> near_lights;  // (squared distance, bulb), nearest first
  std::array<float, 3 * kMaxLights> lights{};                   // their positions from the scene origin (m)
};

CameraRenderer::CameraRenderer(const RoadMap& map, CameraConfig config)
    : config_(std::move(config)),
      chunks_(map, config_, DrawDistance(config_) + kChunkRangeSlack),
      gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  g.context.MakeCurrent();
  Program(false, 0);  // compile the clear-weather variants now (the first frame stays quick)
  Program(true, 0);

  const int n = static_cast<int>(config_.rig.cameras.size());
  const int w = config_.rig.cameras.front().width, h = config_.rig.cameras.front().height;
  g.CreateFramebuffer(w, h * n);
  g.UploadMeshes(config_.detail);
  g.CreateSignalTexture(map.stop_lines.size());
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
  gl_->context.MakeCurrent();
  SizeImages(out);
  out.tick = world.tick;

  Frame f;
  f.light = LightingFor(world.weather);
  f.range = DrawDistance(config_);
  f.detail_range = DetailDistance(config_);
  f.near = config_.near_plane;
  f.far = f.range + 20.0;
  f.t_s = world.time();
  UploadSignals(world.stop_lines);
  ComputeViews(world.ego.pose, f);
  UpdateChunks(world.ego.pose, f);
  CollectInstances(world.actors, f);
  UploadInstances();
  FindStreetLights(world.ego.pose, f);

  BeginFrame();
  const SceneLighting& light = f.light;
  const int scene_variant = (light.lamps > 0.01f ? kVariantLamps : 0) | (light.rain > 0.02f ? kVariantRain : 0);
  GlProgram& sp = Program(false, scene_variant);
  GlProgram& sk = Program(true, light.cloudiness > 0.1f ? kVariantClouds : 0);
  SetSceneUniforms(sp, world.ego, f);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);  // the flipped projection mirrors the winding
  for (int k = 0; k < static_cast<int>(f.views.size()); ++k) DrawCamera(k, f, sp, sk);
  ReadBack(f, out);
}

void CameraRenderer::SizeImages(CameraImages& out) const {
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
}

void CameraRenderer::UploadSignals(const std::vector<SignalState>& stop_lines) {
  Gl& g = *gl_;
  bool changed = false;
  for (std::size_t k = 0; k < stop_lines.size() && k < g.signal_states.size(); ++k) {
    const auto v = static_cast<std::uint8_t>(stop_lines[k]);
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
}

void CameraRenderer::ComputeViews(const Pose2& ego, Frame& f) const {
  const auto& cams = config_.rig.cameras;
  const Eigen::Matrix3d ego_rot = EgoRotation(ego.yaw);
  f.views.clear();
  for (const CameraSpec& c : cams)
    f.views.push_back(MakeCameraView(c, ego, ego_rot, chunks_.origin(), f.range, f.near, f.far));
}

// The chunks around the ego resident (new ones uploaded, evicted ones freed) and listed in f.
void CameraRenderer::UpdateChunks(const Pose2& ego, Frame& f) {
  Gl& g = *gl_;
  f.chunks = chunks_.Update(ego.position());
  for (std::uint64_t id : chunks_.evicted()) {
    const auto it = g.chunk_buffers.find(id);
    if (it == g.chunk_buffers.end()) continue;
    Gl::FreeChunk(it->second);
    g.chunk_buffers.erase(it);
  }
  for (const SceneChunk* c : chunks_.built()) g.UploadChunk(*c);
  stats_.scene_triangles = chunks_.resident_triangles();
  stats_.scene_chunks = chunks_.num_resident();
  stats_.chunks_built = chunks_.chunks_built();
}

// Instances per camera (culled to each wedge): vehicles then pedestrians.
void CameraRenderer::CollectInstances(const std::vector<Actor>& actors, Frame& f) {
  Gl& g = *gl_;
  const int n = static_cast<int>(f.views.size());
  g.instances.clear();
  f.ranges.assign(n, {});
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < n; ++k) {
      f.ranges[k][pass * 2] = static_cast<int>(g.instances.size());
      for (const Actor& a : actors) {
        const bool vehicle = a.kind == ActorKind::Vehicle;
        if (vehicle != (pass == 0)) continue;
        const double radius = vehicle ? 0.5 * std::hypot(a.length, a.width) : 1.0;
        if (!f.views[k].wedge.Sees(a.center, radius)) continue;
        g.instances.push_back(ActorInstance(a, vehicle, chunks_.origin(), config_.scenery_seed, f.t_s));
      }
      f.ranges[k][pass * 2 + 1] = static_cast<int>(g.instances.size()) - f.ranges[k][pass * 2];
    }
}

void CameraRenderer::UploadInstances() {
  Gl& g = *gl_;
  glBindBuffer(GL_ARRAY_BUFFER, g.inst_vbo);
  const std::size_t bytes = std::max<std::size_t>(1, g.instances.size()) * sizeof(Instance);
  if (bytes > g.inst_capacity) {
    g.inst_capacity = std::max(bytes, 2 * g.inst_capacity);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.inst_capacity), nullptr, GL_STREAM_DRAW);
  }
  if (!g.instances.empty())
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.instances.size() * sizeof(Instance)),
                    g.instances.data());
}

// Street lights nearest the ego (when the lamps are on).
void CameraRenderer::FindStreetLights(const Pose2& ego, Frame& f) const {
  const Vec2 o = chunks_.origin();
  auto& near_lights = f.near_lights;
  if (f.light.lamps > 0.01) {
    for (const SceneChunk* c : f.chunks)
      for (const Eigen::Vector3d& bulb : c->scene.street_lights) {
        const double d = Vec2(bulb.x() - ego.x, bulb.y() - ego.y).squaredNorm();
        if (d < 70.0 * 70.0) near_lights.emplace_back(d, bulb);
      }
    std::sort(near_lights.begin(), near_lights.end(), [](const auto& a, const auto& b) {
      return a.first < b.first || (a.first == b.first && std::make_tuple(a.second.x(), a.second.y()) <
                                                             std::make_tuple(b.second.x(), b.second.y()));
    });
    if (near_lights.size() > kMaxLights) near_lights.resize(kMaxLights);
  }
  for (std::size_t i = 0; i < near_lights.size(); ++i) {
    const Eigen::Vector3d& p = near_lights[i].second;
    f.lights[3 * i] = static_cast<float>(p.x() - o.x());
    f.lights[3 * i + 1] = static_cast<float>(p.y() - o.y());
    f.lights[3 * i + 2] = static_cast<float>(p.z());
  }
}

// The framebuffer, all cameras' viewport, depth test on and cleared.
void CameraRenderer::BeginFrame() {
  const auto& cams = config_.rig.cameras;
  const int n = static_cast<int>(cams.size());
  const int w = cams.front().width, h = cams.front().height;
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->fbo);
  const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(config_.semantic ? 2 : 1, bufs);
  glViewport(0, 0, w, h * n);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
}

// The scene program's uniforms that every camera shares: lighting, time, signals, the ego's
// headlights, the street lights.
void CameraRenderer::SetSceneUniforms(GlProgram& sp, const EgoState& ego_state, const Frame& f) {
  const SceneLighting& light = f.light;
  const Vec2 o = chunks_.origin();
  const Pose2& ego = ego_state.pose;
  sp.Use();
  SetVec3(sp.Uniform("u_sun_dir"), light.sun_dir);
  SetVec3(sp.Uniform("u_sun_color"), light.sun_color);
  SetVec3(sp.Uniform("u_ambient"), light.ambient);
  SetVec3(sp.Uniform("u_fog_color"), light.fog_color);
  SetVec3(sp.Uniform("u_sky_zenith"), light.sky_zenith);
  SetVec3(sp.Uniform("u_sky_horizon"), light.sky_horizon);
  glUniform1f(sp.Uniform("u_fog_density"), light.fog_density);
  glUniform1f(sp.Uniform("u_wet"), light.wetness);
  glUniform1f(sp.Uniform("u_rain"), light.rain);
  glUniform1f(sp.Uniform("u_lamps"), light.lamps);
  glUniform1f(sp.Uniform("u_time"), static_cast<float>(f.t_s));
  glUniform1i(sp.Uniform("u_signals"), 0);
  const Vec2 head = ego.position() + ego.forward() * (0.5 * ego_state.length);
  glUniform3f(sp.Uniform("u_ego_pos"), static_cast<float>(head.x() - o.x()), static_cast<float>(head.y() - o.y()),
              0.7f);
  const Eigen::Vector3f fwd =
      Eigen::Vector3f(static_cast<float>(std::cos(ego.yaw)), static_cast<float>(std::sin(ego.yaw)), -0.08f)
          .normalized();
  SetVec3(sp.Uniform("u_ego_fwd"), fwd);
  glUniform1i(sp.Uniform("u_num_lights"), static_cast<int>(f.near_lights.size()));
  glUniform3fv(sp.Uniform("u_lights"), kMaxLights, f.lights.data());
}

// Camera k's pass: its viewport and view, the static tiles in view, the actors, then the sky.
void CameraRenderer::DrawCamera(int k, const Frame& f, GlProgram& sp, GlProgram& sk) {
  const CameraView& v = f.views[k];
  const Vec2 o = chunks_.origin();
  const int w = config_.rig.cameras.front().width, h = config_.rig.cameras.front().height;
  glViewport(0, k * h, w, h);
  sp.Use();
  glUniformMatrix4fv(sp.Uniform("u_vp"), 1, GL_FALSE, v.vp.data());
  glUniform3f(sp.Uniform("u_cam"), static_cast<float>(v.pos.x() - o.x()), static_cast<float>(v.pos.y() - o.y()),
              static_cast<float>(v.pos.z()));
  std::size_t tris = DrawStaticTiles(v.wedge, f.detail_range, f, sp);
  tris += DrawActors(f.ranges[k], sp);
  stats_.submitted_triangles[k] = tris;
  DrawSky(k, v, f, sk);
}

// The static tiles inside the wedge, chunk by chunk nearest first, each chunk's tiles front to
// back (early depth rejection) as one multi-draw; their detail only within detail_range m.
// Returns the triangles submitted.
std::size_t CameraRenderer::DrawStaticTiles(const ViewWedge& wedge, double detail_range, const Frame& f,
                                            GlProgram& sp) {
  glUniform1i(sp.Uniform("u_mode"), 0);
  std::size_t tris = 0;
  for (const SceneChunk* c : f.chunks) tris += DrawChunkTiles(*c, wedge, detail_range);
  return tris;
}

std::size_t CameraRenderer::DrawChunkTiles(const SceneChunk& chunk, const ViewWedge& wedge, double detail_range) {
  Gl& g = *gl_;
  const std::vector<SceneTile>& tiles = chunk.scene.tiles;
  g.visible.clear();
  g.visible_count.clear();
  for (int i = 0; i < static_cast<int>(tiles.size()); ++i) {
    const SceneTile& t = tiles[i];
    if (!wedge.SeesBox(t.bounds)) continue;
    const Vec2 q(std::clamp(wedge.apex.x(), t.bounds.min.x(), t.bounds.max.x()),
                 std::clamp(wedge.apex.y(), t.bounds.min.y(), t.bounds.max.y()));
    const double d2 = (q - wedge.apex).squaredNorm();
    const int count = t.base_count + (d2 <= detail_range * detail_range ? t.detail_count : 0);
    if (count == 0) continue;
    g.visible.emplace_back(d2, i);
    g.visible_count.push_back(count);
  }
  if (g.visible.empty()) return 0;
  g.order.resize(g.visible.size());
  for (std::size_t i = 0; i < g.order.size(); ++i) g.order[i] = static_cast<int>(i);
  std::sort(g.order.begin(), g.order.end(), [&](int a, int b) { return g.visible[a] < g.visible[b]; });
  g.firsts.clear();
  g.counts.clear();
  std::size_t tris = 0;
  for (int i : g.order) {
    g.firsts.push_back(tiles[g.visible[i].second].first);
    g.counts.push_back(g.visible_count[i]);
    tris += static_cast<std::size_t>(g.visible_count[i]) / 3;
  }
  glBindVertexArray(g.chunk_buffers.at(chunk.id).vao);
  glMultiDrawArrays(GL_TRIANGLES, g.firsts.data(), g.counts.data(), static_cast<GLsizei>(g.firsts.size()));
  return tris;
}

// The camera's instances (r: car first, car count, ped first, ped count). Returns the triangles.
std::size_t CameraRenderer::DrawActors(const std::array<int, 4>& r, GlProgram& sp) {
  const Gl& g = *gl_;
  std::size_t tris = 0;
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
  return tris;
}

// Sky where nothing was drawn in camera k's viewport (depth test on, depth writes off).
void CameraRenderer::DrawSky(int k, const CameraView& v, const Frame& f, GlProgram& sk) {
  const SceneLighting& light = f.light;
  const CameraSpec& c = config_.rig.cameras[k];
  const int w = config_.rig.cameras.front().width, h = config_.rig.cameras.front().height;
  glDisable(GL_CULL_FACE);
  sk.Use();
  const Eigen::Matrix3d km = c.Intrinsics();
  glUniform4f(sk.Uniform("u_viewport"), 0.0f, static_cast<float>(k * h), static_cast<float>(w), static_cast<float>(h));
  glUniform4f(sk.Uniform("u_intr"), static_cast<float>(km(0, 0)), static_cast<float>(km(1, 1)),
              static_cast<float>(km(0, 2)), static_cast<float>(km(1, 2)));
  const Eigen::Matrix3f rot = v.rot.cast<float>();
  glUniformMatrix3fv(sk.Uniform("u_cam_rot"), 1, GL_FALSE, rot.data());
  SetVec3(sk.Uniform("u_sun_dir"), light.sun_dir);
  SetVec3(sk.Uniform("u_sun_color"), light.sun_color * (1.0f - 0.9f * light.cloudiness));
  SetVec3(sk.Uniform("u_sky_zenith"), light.sky_zenith);
  SetVec3(sk.Uniform("u_sky_horizon"), light.sky_horizon);
  SetVec3(sk.Uniform("u_fog_color"), light.fog_color);
  SetVec3(sk.Uniform("u_ground"),
          Eigen::Vector3f(0.3f, 0.42f, 0.2f).cwiseProduct(light.ambient + light.sun_color * 0.5f));
  glUniform1f(sk.Uniform("u_cloud"), light.cloudiness);
  glUniform1f(sk.Uniform("u_rain"), light.rain);
  glUniform1f(sk.Uniform("u_time"), static_cast<float>(f.t_s));
  glBindVertexArray(gl_->sky_vao);
  glDepthMask(GL_FALSE);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
}

// Read back: rows come out top-down and cameras stacked, i.e. (n, h, w, 3); depth from the
// depth buffer to metres along the optical axis (infinity where nothing was drawn).
void CameraRenderer::ReadBack(const Frame& f, CameraImages& out) {
  const int n = out.count, w = out.width, h = out.height;
  const double near = f.near, far = f.far;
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
