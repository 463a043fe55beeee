// GlContext: the one place that owns an OSMesa off-screen OpenGL context (no display, no GPU:
// Mesa's llvmpipe on the CPU). Each CameraRenderer owns one; MakeCurrent() binds it to the
// calling thread before any GL call. Requires GL >= 3.3 core (llvmpipe gives 4.5 core).
// Never link libGL/OpenGL::GL next to libOSMesa: every GL call would silently do nothing.
#pragma once

#include <string>
#include <vector>

struct osmesa_context;

namespace sd {

class GlContext {
 public:
  // Throws std::runtime_error when OSMesa cannot create a core 3.3 context or GL_VERSION is null.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the context to this thread (cheap when already current). Rendering goes to FBOs;
  // the OSMesa window buffer is a 16 x 16 dummy.
  void MakeCurrent();
  const std::string& version() const { return version_; }
  const std::string& renderer() const { return renderer_; }

 private:
  osmesa_context* ctx_ = nullptr;
  std::vector<unsigned char> dummy_;  // the OSMesa colour buffer (unused)
  std::string version_, renderer_;
};

}  // namespace sd
