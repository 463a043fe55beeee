#include "render/camera/actor_meshes.hpp"

namespace sd {
namespace {
using V3 = Eigen::Vector3f;
constexpr Rgb kTyre{24, 24, 26}, kGlassTint{40, 50, 60}, kTail{120, 20, 20}, kHead{230, 230, 210};
constexpr Rgb kSkin{200, 160, 130}, kTrousers{48, 52, 70}, kShoes{30, 30, 30};
}  // namespace

std::vector<Vertex> VehicleMesh(DetailLevel detail) {
  MeshBuilder m;
  const bool wheels = detail != DetailLevel::Low;
  const float floor = wheels ? 0.2f : 0.12f;
  m.Set({255, 255, 255}, semantic::kVehicle, material::kPaint);
  m.LocalBox(V3(-0.5f, -0.5f, floor), V3(0.5f, 0.5f, 0.55f));
  m.Set(kGlassTint, semantic::kVehicle, material::kGlass);
  m.LocalBox(V3(-0.3f, -0.44f, 0.55f), V3(0.2f, 0.44f, 0.93f));
  m.Set({255, 255, 255}, semantic::kVehicle, material::kPaint);
  m.LocalBox(V3(-0.29f, -0.42f, 0.93f), V3(0.18f, 0.42f, 1.0f));
  // Lights: quads just outside the front (+x) and rear (-x) faces.
  for (float y : {-0.36f, 0.26f}) {
    const float w = 0.1f;
    m.Set(kHead, semantic::kVehicle, material::kHeadLight);
    m.Quad(V3(0.502f, y, 0.4f), V3(0.502f, y + w, 0.4f), V3(0.502f, y + w, 0.5f), V3(0.502f, y, 0.5f));
    m.Set(kTail, semantic::kVehicle, material::kBrakeLight);
    m.Quad(V3(-0.502f, y + w, 0.4f), V3(-0.502f, y, 0.4f), V3(-0.502f, y, 0.5f), V3(-0.502f, y + w, 0.5f));
  }
  if (wheels) {
    m.Set(kTyre, semantic::kVehicle);
    for (float x : {-0.32f, 0.32f})
      for (float y : {-0.5f, 0.5f}) m.LocalBox(V3(x - 0.08f, y - 0.06f, 0.0f), V3(x + 0.08f, y + 0.06f, 0.3f));
  }
  return m.vertices();
}

std::vector<Vertex> PedestrianMesh(DetailLevel detail) {
  MeshBuilder m;
  if (detail == DetailLevel::Low) {
    m.Set(kTrousers, semantic::kPedestrian);
    m.LocalBox(V3(-0.1f, -0.17f, 0.0f), V3(0.1f, 0.17f, 0.85f));
    m.Set({255, 255, 255}, semantic::kPedestrian, material::kPaint);
    m.LocalBox(V3(-0.12f, -0.21f, 0.85f), V3(0.12f, 0.21f, 1.45f));
    m.Set(kSkin, semantic::kPedestrian);
    m.LocalBox(V3(-0.1f, -0.1f, 1.48f), V3(0.1f, 0.1f, 1.72f));
    return m.vertices();
  }
  for (int side = 0; side < 2; ++side) {
    const float y = side == 0 ? 0.1f : -0.1f;
    const auto leg = static_cast<std::uint16_t>(side == 0 ? 1 : 2);
    m.Set(kTrousers, semantic::kPedestrian, material::kMatte, leg);
    m.LocalBox(V3(-0.07f, y - 0.07f, 0.08f), V3(0.07f, y + 0.07f, 0.88f));
    m.Set(kShoes, semantic::kPedestrian, material::kMatte, leg);
    m.LocalBox(V3(-0.07f, y - 0.07f, 0.0f), V3(0.13f, y + 0.07f, 0.08f));
    const float ya = side == 0 ? 0.27f : -0.27f;
    m.Set({255, 255, 255}, semantic::kPedestrian, material::kPaint, static_cast<std::uint16_t>(side == 0 ? 3 : 4));
    m.LocalBox(V3(-0.05f, ya - 0.05f, 0.9f), V3(0.05f, ya + 0.05f, 1.42f));
  }
  m.Set({255, 255, 255}, semantic::kPedestrian, material::kPaint);
  m.LocalBox(V3(-0.12f, -0.21f, 0.86f), V3(0.12f, 0.21f, 1.45f));
  m.Set(kSkin, semantic::kPedestrian);
  m.LocalBox(V3(-0.1f, -0.1f, 1.48f), V3(0.11f, 0.1f, 1.72f));
  return m.vertices();
}

}  // namespace sd
