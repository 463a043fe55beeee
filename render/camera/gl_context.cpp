#include "render/camera/gl_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>

#include "render/camera/gl_api.hpp"

namespace sd {

GlContext::GlContext() : dummy_(16 * 16 * 4, 0) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesa: cannot create a GL 3.3 core context (is libOSMesa installed?)");
  MakeCurrent();
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!v)
    throw std::runtime_error(
        "OSMesa: GL_VERSION is null: libGL is linked next to libOSMesa (never link OpenGL::GL or -lGL)");
  version_ = v;
  renderer_ = r ? r : "";
}

GlContext::~GlContext() {
  if (ctx_) OSMesaDestroyContext(ctx_);
}

void GlContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == ctx_) return;
  if (!OSMesaMakeCurrent(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, 16, 16))
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
}

}  // namespace sd
