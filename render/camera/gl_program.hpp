// GlProgram: a linked GLSL program (vertex + fragment shader) with cached uniform locations.
// Compile and link errors throw std::runtime_error with the driver's log.
#pragma once

#include <string>
#include <unordered_map>

namespace sd {

class GlProgram {
 public:
  GlProgram(const std::string& vertex_source, const std::string& fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  void Use() const;
  // Location of a uniform (-1 when the driver optimised it away); looked up once.
  int Uniform(const char* name);
  unsigned id() const { return id_; }

 private:
  unsigned id_ = 0;
  std::unordered_map<std::string, int> uniforms_;
};

}  // namespace sd
