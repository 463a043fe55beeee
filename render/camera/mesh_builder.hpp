// MeshBuilder: triangle soup in the renderer's one vertex format, with the primitives the
// scene is made of (quads, extruded boxes, strips along polylines, polygon fans, prisms).
// Positions are float metres relative to a chosen origin (the scene origin for static
// geometry, the object centre for instanced meshes), z up; triangles wind counter-clockwise
// seen from outside (the renderer culls back faces).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace sd {

// Surface kinds the fragment shader treats differently (Vertex::material).
namespace material {
constexpr std::uint8_t kMatte = 0;
constexpr std::uint8_t kRoad = 1;                                      // darkens and reflects the sky when wet
constexpr std::uint8_t kGlass = 2;                                     // windows: dark, a little sky reflection
constexpr std::uint8_t kStreetLamp = 3;                                // emissive at night
constexpr std::uint8_t kLampRed = 4, kLampYellow = 5, kLampGreen = 6;  // signal lamps; aux = stop line
constexpr std::uint8_t kPaint = 7;                                     // vehicle body: instance colour
constexpr std::uint8_t kBrakeLight = 8;                                // bright when the instance brakes
constexpr std::uint8_t kHeadLight = 9;                                 // emissive when lamps are on
constexpr std::uint8_t kWater = 10;                                    // unused reserve
}  // namespace material

struct Vertex {
  float p[3];         // m
  std::int8_t n[4];   // normal * 127 (w unused)
  std::uint8_t c[4];  // albedo RGB (a unused)
  std::uint8_t cls;   // semantic class (semantic::k*)
  std::uint8_t mat;   // material::k*
  std::uint16_t aux;  // signal lamps: stop-line index; pedestrians: limb id
};
static_assert(sizeof(Vertex) == 24);

using Rgb = std::array<std::uint8_t, 3>;

class MeshBuilder {
 public:
  std::vector<Vertex>& vertices() { return v_; }
  const std::vector<Vertex>& vertices() const { return v_; }
  std::size_t triangles() const { return v_.size() / 3; }

  // Current attributes for the next primitives.
  void Set(Rgb color, std::uint8_t cls, std::uint8_t mat = material::kMatte, std::uint16_t aux = 0);

  void Triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c);
  // Quad a b c d (counter-clockwise seen from the side its normal points to).
  void Quad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, const Eigen::Vector3f& d);
  // Flat polygon at height z, fan from its centroid (fine for star-shaped outlines).
  void PolygonFan(const Polyline& outline, const Vec2& origin, float z);
  // Flat strip of `width` along a polyline at height z.
  void Strip(const Polyline& centre, double width, const Vec2& origin, float z);
  // Vertical wall from z0 to z1 along a polyline (visible from the line's right side, and
  // from both sides when `two_sided`).
  void Wall(const Polyline& line, const Vec2& origin, float z0, float z1, bool two_sided = false);
  // Box from footprint (centre, yaw, half extents) between z0 and z1; no bottom face.
  void Box(const Vec2& center, double yaw, double half_l, double half_w, float z0, float z1, const Vec2& origin);
  // Box in local coordinates (axis aligned) from lo to hi; no bottom face.
  void LocalBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi);
  // Upright prism of `sides` sides (radius r) on `base`, tapering to r_top (0: a cone), with a
  // top cap unless `cap` is false.
  void Prism(const Eigen::Vector3f& base, float r, float r_top, float height, int sides, bool cap = true);
  // Octahedron-like blob (a crown): 8 triangles around centre with radii (rx, rz).
  void Blob(const Eigen::Vector3f& center, float rx, float rz);

 private:
  void Push(const Eigen::Vector3f& p, const Eigen::Vector3f& n);
  std::vector<Vertex> v_;
  Rgb color_{128, 128, 128};
  std::uint8_t cls_ = 0, mat_ = 0;
  std::uint16_t aux_ = 0;
};

}  // namespace sd
