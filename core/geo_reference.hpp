// GeoReference: conversion between the map frame (x east, y north, m) and WGS84
// latitude/longitude (degrees), from a SUMO net's <location> (netOffset + PROJ string).
// x_map = x_projected + net_offset.x, as SUMO defines it. Uses PROJ.
#pragma once

#include <memory>
#include <string>

#include "core/geometry.hpp"

namespace sd {

struct LatLon {
  double lat = 0, lon = 0;  // degrees WGS84
};

class GeoReference {
 public:
  GeoReference();
  ~GeoReference();
  GeoReference(const GeoReference&);
  GeoReference& operator=(const GeoReference&);
  GeoReference(GeoReference&&) noexcept;
  GeoReference& operator=(GeoReference&&) noexcept;

  // proj: a PROJ string such as "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
  // "!" or empty means no projection (ToGeo then throws). Throws ConfigError on a bad string.
  void Set(const Vec2& net_offset, const std::string& proj);
  bool valid() const;
  const std::string& proj() const { return proj_; }
  const Vec2& net_offset() const { return net_offset_; }

  LatLon ToGeo(const Vec2& xy) const;
  Vec2 FromGeo(const LatLon& ll) const;

 private:
  struct Impl;
  Vec2 net_offset_{0, 0};
  std::string proj_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sd
