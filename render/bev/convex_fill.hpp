// FillConvex: a minimal scanline fill of a small convex polygon into one uint8 plane, for the
// many tiny boxes and lines of the BEV (cv::fillConvexPoly costs more in call overhead than in
// pixels here). A pixel is set when its centre (integer coordinates) lies inside the polygon.
#pragma once

#include <cstdint>
#include <opencv2/core/types.hpp>

namespace sd {

// `pts` are float pixel coordinates (x = col, y = row) of a convex polygon in either winding.
void FillConvex(std::uint8_t* plane, int width, int height, const cv::Point2f* pts, int n, std::uint8_t value);

// A straight band of `thickness` px between two pixel points (flat ends), as a quad.
void FillBand(std::uint8_t* plane, int width, int height, cv::Point2f a, cv::Point2f b, float thickness,
              std::uint8_t value);

}  // namespace sd
