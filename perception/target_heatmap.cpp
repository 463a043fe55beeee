#include "perception/target_heatmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sd {

cv::Point2f EgoToBevPixel(const BevSpec& spec, double x_ego, double y_ego) {
  return {static_cast<float>(spec.ego_col - spec.pixels_per_meter * y_ego),
          static_cast<float>(spec.ego_row() - spec.pixels_per_meter * x_ego)};
}

cv::Point2f TargetHeatmapPeak(const BevSpec& spec, double x_ego, double y_ego) {
  const double c0 = spec.ego_col, r0 = spec.ego_row();
  const double dc = -spec.pixels_per_meter * y_ego, dr = -spec.pixels_per_meter * x_ego;
  const double max_c = spec.width - 1, max_r = spec.height - 1;
  // Largest t in [0, 1] keeping (c0 + t dc, r0 + t dr) inside [0, max_c] x [0, max_r].
  double t = 1.0;
  if (c0 + dc > max_c) t = std::min(t, (max_c - c0) / dc);
  if (c0 + dc < 0) t = std::min(t, -c0 / dc);
  if (r0 + dr > max_r) t = std::min(t, (max_r - r0) / dr);
  if (r0 + dr < 0) t = std::min(t, -r0 / dr);
  return {static_cast<float>(c0 + t * dc), static_cast<float>(r0 + t * dr)};
}

void RenderTargetHeatmap(const BevSpec& spec, double x_ego, double y_ego, double sigma_m, std::uint8_t* plane) {
  std::memset(plane, 0, static_cast<std::size_t>(spec.plane_size()));
  if (!std::isfinite(x_ego) || !std::isfinite(y_ego) || !std::isfinite(sigma_m) || sigma_m <= 0) return;
  const cv::Point2f peak = TargetHeatmapPeak(spec, x_ego, y_ego);
  const double sigma_px = sigma_m * spec.pixels_per_meter;
  const double k = -1.0 / (2.0 * sigma_px * sigma_px);
  // 255 exp(-d^2 / 2 sigma^2) < 0.5 beyond d = sqrt(2 ln 510) sigma = 3.53 sigma: 4 sigma is exact.
  const double reach = 4.0 * sigma_px;
  const int c_lo = std::max(0, static_cast<int>(std::floor(peak.x - reach)));
  const int c_hi = std::min(spec.width - 1, static_cast<int>(std::ceil(peak.x + reach)));
  const int r_lo = std::max(0, static_cast<int>(std::floor(peak.y - reach)));
  const int r_hi = std::min(spec.height - 1, static_cast<int>(std::ceil(peak.y + reach)));
  for (int r = r_lo; r <= r_hi; ++r) {
    const double dr = r - peak.y;
    std::uint8_t* row = plane + static_cast<std::size_t>(r) * spec.width;
    for (int c = c_lo; c <= c_hi; ++c) {
      const double dc = c - peak.x;
      row[c] = static_cast<std::uint8_t>(std::lround(255.0 * std::exp(k * (dr * dr + dc * dc))));
    }
  }
}

}  // namespace sd
