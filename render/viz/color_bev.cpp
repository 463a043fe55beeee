#include "render/viz/color_bev.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace sd {
namespace {

inline void Blend(cv::Vec3b& px, const cv::Vec3b& c, int alpha256) {
  for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>((px[k] * (256 - alpha256) + c[k] * alpha256) >> 8);
}

}  // namespace

cv::Mat ColorBev(const std::uint8_t* planes, const BevSpec& spec, int scale) {
  const int w = spec.width, h = spec.height;
  const std::size_t P = static_cast<std::size_t>(w) * h;
  const cv::Vec3b road(90, 90, 90), route(60, 130, 200), solid(255, 255, 255), broken(170, 170, 170),
      vehicle(230, 110, 30), pedestrian(230, 230, 40), green(40, 200, 40), yellow(30, 210, 240), red(30, 30, 230),
      zone(200, 40, 200);
  const int fade[bev::kHistory] = {64, 112, 176, 256};  // oldest .. current
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int r = 0; r < h; ++r) {
    cv::Vec3b* row = img.ptr<cv::Vec3b>(r);
    for (int c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      cv::Vec3b& px = row[c];
      if (planes[bev::kRoad * P + i]) px = road;
      if (planes[bev::kRoute * P + i]) Blend(px, route, 128);
      const std::uint8_t m = planes[bev::kLane * P + i];
      if (m) px = m >= 200 ? solid : broken;
      for (int k = 0; k < bev::kHistory; ++k) {
        const std::uint8_t s = planes[(bev::kStopLines + k) * P + i];
        if (s) {
          const cv::Vec3b& col = s == spec.light_green    ? green
                                 : s == spec.light_yellow ? yellow
                                 : s == spec.light_red    ? red
                                                          : zone;
          Blend(px, col, fade[k]);
        }
        if (planes[(bev::kVehicles + k) * P + i]) Blend(px, vehicle, fade[k]);
        if (planes[(bev::kPedestrians + k) * P + i]) Blend(px, pedestrian, fade[k]);
      }
    }
  }
  // The ego: a 4.6 m x 1.9 m box at its pixel, forward up.
  const double ppm = spec.pixels_per_meter;
  const cv::Point2f c(static_cast<float>(spec.ego_col), static_cast<float>(spec.ego_row()));
  const float hl = static_cast<float>(2.3 * ppm), hw = static_cast<float>(0.95 * ppm);
  cv::rectangle(img, cv::Point(cvRound(c.x - hw), cvRound(c.y - hl)), cv::Point(cvRound(c.x + hw), cvRound(c.y + hl)),
                cv::Scalar(255, 255, 255), cv::FILLED);
  if (scale > 1) {
    cv::Mat big;
    cv::resize(img, big, cv::Size(w * scale, h * scale), 0, 0, cv::INTER_NEAREST);
    return big;
  }
  return img;
}

}  // namespace sd
