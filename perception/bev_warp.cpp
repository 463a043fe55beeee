#include "perception/bev_warp.hpp"

#include <cstring>
#include <opencv2/imgproc.hpp>

namespace sd {

void WarpBevPlane(const BevSpec& spec, const std::uint8_t* src, const Pose2& from, const Pose2& to, std::uint8_t* dst) {
  const std::size_t P = static_cast<std::size_t>(spec.plane_size());
  if (from.x == to.x && from.y == to.y && from.yaw == to.yaw) {
    std::memcpy(dst, src, P);
    return;
  }
  // Destination pixel -> map frame -> source pixel: affine, from three points.
  const BevFrame dst_frame(spec, to), src_frame(spec, from);
  const cv::Point2f q0 = src_frame.ToPixel(dst_frame.ToWorld({0.f, 0.f}));
  const cv::Point2f q1 = src_frame.ToPixel(dst_frame.ToWorld({1.f, 0.f}));
  const cv::Point2f q2 = src_frame.ToPixel(dst_frame.ToWorld({0.f, 1.f}));
  const cv::Matx23d m(q1.x - q0.x, q2.x - q0.x, q0.x, q1.y - q0.y, q2.y - q0.y, q0.y);
  const cv::Mat in(spec.height, spec.width, CV_8UC1, const_cast<std::uint8_t*>(src));
  cv::Mat out(spec.height, spec.width, CV_8UC1, dst);
  cv::warpAffine(in, out, m, out.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
}

}  // namespace sd
