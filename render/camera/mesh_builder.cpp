#include "render/camera/mesh_builder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sd {
namespace {
Eigen::Vector3f V3(const Vec2& p, const Vec2& o, float z) {
  return {static_cast<float>(p.x() - o.x()), static_cast<float>(p.y() - o.y()), z};
}
}  // namespace

void MeshBuilder::Set(Rgb color, std::uint8_t cls, std::uint8_t mat, std::uint16_t aux) {
  color_ = color;
  cls_ = cls;
  mat_ = mat;
  aux_ = aux;
}

void MeshBuilder::Push(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  Vertex v{};
  v.p[0] = p.x();
  v.p[1] = p.y();
  v.p[2] = p.z();
  for (int k = 0; k < 3; ++k) v.n[k] = static_cast<std::int8_t>(std::lround(std::clamp(n[k], -1.0f, 1.0f) * 127));
  v.c[0] = color_[0];
  v.c[1] = color_[1];
  v.c[2] = color_[2];
  v.c[3] = 255;
  v.cls = cls_;
  v.mat = mat_;
  v.aux = aux_;
  v_.push_back(v);
}

void MeshBuilder::Triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  Eigen::Vector3f n = (b - a).cross(c - a);
  const float len = n.norm();
  if (len < 1e-9f) return;
  n /= len;
  Push(a, n);
  Push(b, n);
  Push(c, n);
}

void MeshBuilder::Quad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                       const Eigen::Vector3f& d) {
  Triangle(a, b, c);
  Triangle(a, c, d);
}

void MeshBuilder::PolygonFan(const Polyline& outline, const Vec2& origin, float z) {
  if (outline.size() < 3) return;
  Polyline pts = outline;
  if ((pts.front() - pts.back()).norm() < 1e-6) pts.pop_back();
  if (pts.size() < 3) return;
  double area = 0;
  Vec2 c(0, 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % pts.size()];
    area += a.x() * b.y() - b.x() * a.y();
    c += a;
  }
  c /= static_cast<double>(pts.size());
  const bool ccw = area > 0;
  const Eigen::Vector3f up(0, 0, 1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % pts.size()];
    if (ccw)
      Triangle(V3(c, origin, z), V3(a, origin, z), V3(b, origin, z));
    else
      Triangle(V3(c, origin, z), V3(b, origin, z), V3(a, origin, z));
  }
}

void MeshBuilder::Strip(const Polyline& centre, double width, const Vec2& origin, float z) {
  if (centre.size() < 2) return;
  const Polyline l = OffsetPolyline(centre, 0.5 * width), r = OffsetPolyline(centre, -0.5 * width);
  for (std::size_t i = 0; i + 1 < centre.size(); ++i)
    Quad(V3(r[i], origin, z), V3(r[i + 1], origin, z), V3(l[i + 1], origin, z), V3(l[i], origin, z));
}

void MeshBuilder::Wall(const Polyline& line, const Vec2& origin, float z0, float z1, bool two_sided) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3f a0 = V3(line[i], origin, z0), b0 = V3(line[i + 1], origin, z0);
    const Eigen::Vector3f a1 = V3(line[i], origin, z1), b1 = V3(line[i + 1], origin, z1);
    Quad(a0, b0, b1, a1);  // faces the right of a->b
    if (two_sided) Quad(b0, a0, a1, b1);
  }
}

void MeshBuilder::Box(const Vec2& center, double yaw, double half_l, double half_w, float z0, float z1,
                      const Vec2& origin) {
  const Vec2 f(std::cos(yaw), std::sin(yaw)), l(-std::sin(yaw), std::cos(yaw));
  const Vec2 c[4] = {center + f * half_l - l * half_w, center + f * half_l + l * half_w,
                     center - f * half_l + l * half_w, center - f * half_l - l * half_w};  // CCW
  for (int i = 0; i < 4; ++i) {
    const Vec2& a = c[i];
    const Vec2& b = c[(i + 1) % 4];
    Quad(V3(a, origin, z0), V3(b, origin, z0), V3(b, origin, z1), V3(a, origin, z1));
  }
  Quad(V3(c[0], origin, z1), V3(c[1], origin, z1), V3(c[2], origin, z1), V3(c[3], origin, z1));
}

void MeshBuilder::LocalBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  const Vec2 c(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()));
  Box(c, 0.0, 0.5 * (hi.x() - lo.x()), 0.5 * (hi.y() - lo.y()), lo.z(), hi.z(), Vec2(0, 0));
}

void MeshBuilder::Prism(const Eigen::Vector3f& base, float r, float r_top, float height, int sides, bool cap) {
  for (int i = 0; i < sides; ++i) {
    const float a0 = 2.0f * static_cast<float>(kPi) * i / sides, a1 = 2.0f * static_cast<float>(kPi) * (i + 1) / sides;
    const Eigen::Vector3f d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3f top = base + Eigen::Vector3f(0, 0, height);
    if (r_top > 0)
      Quad(base + d0 * r, base + d1 * r, top + d1 * r_top, top + d0 * r_top);
    else
      Triangle(base + d0 * r, base + d1 * r, top);
  }
  if (r_top > 0 && cap)
    for (int i = 1; i + 1 < sides; ++i) {
      const Eigen::Vector3f top = base + Eigen::Vector3f(0, 0, height);
      auto d = [&](int k) -> Eigen::Vector3f {  // a value: an Eigen expression would outlive its temporary
        const float a = 2.0f * static_cast<float>(kPi) * k / sides;
        return top + Eigen::Vector3f(std::cos(a), std::sin(a), 0) * r_top;
      };
      Triangle(d(0), d(i), d(i + 1));
    }
}

void MeshBuilder::Blob(const Eigen::Vector3f& c, float rx, float rz) {
  const Eigen::Vector3f top = c + Eigen::Vector3f(0, 0, rz), bottom = c - Eigen::Vector3f(0, 0, rz * 0.6f);
  for (int i = 0; i < 4; ++i) {
    const float a0 = 0.5f * static_cast<float>(kPi) * i + 0.4f, a1 = a0 + 0.5f * static_cast<float>(kPi);
    const Eigen::Vector3f p0 = c + Eigen::Vector3f(std::cos(a0) * rx, std::sin(a0) * rx, 0);
    const Eigen::Vector3f p1 = c + Eigen::Vector3f(std::cos(a1) * rx, std::sin(a1) * rx, 0);
    Triangle(p0, p1, top);
    Triangle(p1, p0, bottom);
  }
}

}  // namespace sd
