#include "perception/dataset/camera_codec.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace sd {

std::vector<std::uint8_t> EncodeJpeg(const std::uint8_t* rgb, int width, int height, int quality) {
  const cv::Mat in(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb));
  cv::Mat bgr;
  cv::cvtColor(in, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> out;
  cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, quality});
  return out;
}

bool DecodeJpeg(const std::vector<std::uint8_t>& jpeg, int width, int height, std::uint8_t* rgb) {
  if (jpeg.size() < 4 || jpeg[0] != 0xFF || jpeg[1] != 0xD8) return false;
  const cv::Mat bgr = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  if (bgr.empty() || bgr.cols != width || bgr.rows != height) return false;
  cv::Mat out(height, width, CV_8UC3, rgb);
  cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
  return true;
}

}  // namespace sd
