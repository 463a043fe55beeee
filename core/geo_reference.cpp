// GeoReference: map frame <-> WGS84 via PROJ's C API. Each object owns its own
// PJ_CONTEXT and transformation (no shared global context), so copies are independent
// and objects may be used from different threads. x_map = x_projected + net_offset.
#include "core/geo_reference.hpp"

#include <proj.h>

#include <cmath>
#include <utility>

#include "core/config_error.hpp"

namespace sd {

struct GeoReference::Impl {
  PJ_CONTEXT* ctx = nullptr;
  PJ* pj = nullptr;  // geographic (lon, lat degrees) <-> projected (m), normalised axis order

  ~Impl() {
    if (pj != nullptr) proj_destroy(pj);
    if (ctx != nullptr) proj_context_destroy(ctx);
  }

  // Builds the transformation for `proj`; throws ConfigError when PROJ rejects it.
  static std::unique_ptr<Impl> Create(const std::string& proj) {
    auto impl = std::make_unique<Impl>();
    impl->ctx = proj_context_create();
    if (impl->ctx == nullptr) {
      throw ConfigError("", "location.projParameter", "could not create a PROJ context");
    }
    proj_log_level(impl->ctx, PJ_LOG_NONE);
    // SUMO writes plain PROJ.4 strings; "+type=crs" makes PROJ read them as a CRS so the
    // geographic CRS of the same datum can be derived from it.
    std::string def = proj;
    if (def.find("+type=crs") == std::string::npos && def.find('+') != std::string::npos) {
      def += " +type=crs";
    }
    PJ* projected = proj_create(impl->ctx, def.c_str());
    if (projected == nullptr) {
      const int err = proj_context_errno(impl->ctx);
      throw ConfigError("", "location.projParameter",
                        "PROJ rejected projection '" + proj + "': " + proj_context_errno_string(impl->ctx, err),
                        "use a PROJ string such as '+proj=utm +zone=32 +ellps=WGS84 "
                        "+datum=WGS84 +units=m +no_defs', or '!' for none");
    }
    PJ* geographic = proj_crs_get_geodetic_crs(impl->ctx, projected);
    PJ* raw = nullptr;
    if (geographic != nullptr) {
      raw = proj_create_crs_to_crs_from_pj(impl->ctx, geographic, projected, nullptr, nullptr);
      proj_destroy(geographic);
    }
    proj_destroy(projected);
    if (raw == nullptr) {
      throw ConfigError("", "location.projParameter", "PROJ could not build a transformation for '" + proj + "'",
                        "check the net's <location projParameter>");
    }
    impl->pj = proj_normalize_for_visualization(impl->ctx, raw);
    if (impl->pj == nullptr) {
      impl->pj = raw;
    } else {
      proj_destroy(raw);
    }
    return impl;
  }
};

namespace {
bool IsNoProjection(const std::string& proj) { return proj.empty() || proj == "!"; }
}  // namespace

GeoReference::GeoReference() = default;
GeoReference::~GeoReference() = default;
GeoReference::GeoReference(GeoReference&&) noexcept = default;
GeoReference& GeoReference::operator=(GeoReference&&) noexcept = default;

GeoReference::GeoReference(const GeoReference& o) : net_offset_(o.net_offset_), proj_(o.proj_) {
  if (o.impl_ != nullptr) impl_ = Impl::Create(proj_);
}

GeoReference& GeoReference::operator=(const GeoReference& o) {
  if (this == &o) return *this;
  GeoReference copy(o);
  *this = std::move(copy);
  return *this;
}

void GeoReference::Set(const Vec2& net_offset, const std::string& proj) {
  std::unique_ptr<Impl> impl;
  if (!IsNoProjection(proj)) impl = Impl::Create(proj);  // may throw; *this unchanged then
  net_offset_ = net_offset;
  proj_ = proj;
  impl_ = std::move(impl);
}

bool GeoReference::valid() const { return impl_ != nullptr; }

LatLon GeoReference::ToGeo(const Vec2& xy) const {
  if (impl_ == nullptr) {
    throw ConfigError("", "location.projParameter",
                      "the map has no geo projection ('" + proj_ + "'), cannot compute lat/lon",
                      "use a net with a <location projParameter> other than '!'");
  }
  PJ_COORD c = proj_coord(xy.x() - net_offset_.x(), xy.y() - net_offset_.y(), 0, 0);
  PJ_COORD g = proj_trans(impl_->pj, PJ_INV, c);
  if (!std::isfinite(g.lp.lam) || !std::isfinite(g.lp.phi)) {
    throw ConfigError("", "location.projParameter", "PROJ could not invert the map position");
  }
  LatLon ll;
  ll.lon = g.lp.lam;
  ll.lat = g.lp.phi;
  return ll;
}

Vec2 GeoReference::FromGeo(const LatLon& ll) const {
  if (impl_ == nullptr) {
    throw ConfigError("", "location.projParameter",
                      "the map has no geo projection ('" + proj_ + "'), cannot project lat/lon",
                      "use a net with a <location projParameter> other than '!'");
  }
  PJ_COORD g = proj_coord(ll.lon, ll.lat, 0, 0);
  PJ_COORD c = proj_trans(impl_->pj, PJ_FWD, g);
  if (!std::isfinite(c.xy.x) || !std::isfinite(c.xy.y)) {
    throw ConfigError("", "location.projParameter", "PROJ could not project the geo position");
  }
  return {c.xy.x + net_offset_.x(), c.xy.y + net_offset_.y()};
}

}  // namespace sd
