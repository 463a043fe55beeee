// CameraRenderer: draws the rig's cameras for one tick with OSMesa (CPU, headless): the
// static scene of the town (built lazily in 128 m chunks around the ego, SceneChunkCache, one
// VBO per resident chunk, drawn per camera as the tiles inside its view wedge and draw
// distance, one multi-draw per chunk, nearest chunk first), the actors as instanced meshes, signal lamps
// from the tick's stop-line states, then the sky. All cameras go into one framebuffer (stacked
// vertically, flipped so rows come out top-down) and are read back with one glReadPixels per
// image kind. Not thread-safe; use from one thread (it binds its own GL context).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/road_map.hpp"
#include "core/world_state.hpp"
#include "render/camera/camera_config.hpp"
#include "render/camera/camera_images.hpp"
#include "render/camera/scene_chunk_cache.hpp"
#include "render/camera/static_scene.hpp"

namespace sd {

class GlProgram;
struct CameraView;
struct ViewWedge;

struct CameraRenderStats {
  std::size_t scene_triangles = 0;               // static scene resident (the cached chunks)
  std::size_t scene_chunks = 0;                  // chunks resident
  std::uint64_t chunks_built = 0;                // chunks built since construction
  std::vector<std::size_t> submitted_triangles;  // last frame, per camera (static + actors)
};

class CameraRenderer {
 public:
  CameraRenderer(const RoadMap& map, CameraConfig config);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // Sizes `out` for the rig (once) and renders every camera from the world's ego pose,
  // actors, signal states and weather.
  void Render(const WorldState& world, CameraImages& out);

  const CameraConfig& config() const { return config_; }
  const SceneChunkCache& scene() const { return chunks_; }
  const CameraRenderStats& stats() const { return stats_; }
  const std::string& gl_version() const;

 private:
  struct Gl;
  struct Frame;  // what the steps of one Render call share (camera_renderer.cpp)
  // The scene (sky = false) or sky program of a shader variant, compiled on first use.
  GlProgram& Program(bool sky, int variant);

  // Render's steps, in their order.
  void SizeImages(CameraImages& out) const;
  void UploadSignals(const std::vector<SignalState>& stop_lines);
  void ComputeViews(const Pose2& ego, Frame& f) const;
  void UpdateChunks(const Pose2& ego, Frame& f);
  void CollectInstances(const std::vector<Actor>& actors, Frame& f);
  void UploadInstances();
  void FindStreetLights(const Pose2& ego, Frame& f) const;
  void BeginFrame();
  void SetSceneUniforms(GlProgram& sp, const EgoState& ego, const Frame& f);
  void DrawCamera(int k, const Frame& f, GlProgram& sp, GlProgram& sk);
  std::size_t DrawStaticTiles(const ViewWedge& wedge, double detail_range, const Frame& f, GlProgram& sp);
  std::size_t DrawChunkTiles(const SceneChunk& chunk, const ViewWedge& wedge, double detail_range);
  std::size_t DrawActors(const std::array<int, 4>& r, GlProgram& sp);
  void DrawSky(int k, const CameraView& v, const Frame& f, GlProgram& sk);
  void ReadBack(const Frame& f, CameraImages& out);

  CameraConfig config_;
  SceneChunkCache chunks_;
  CameraRenderStats stats_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace sd
