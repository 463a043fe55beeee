#include "render/viz/video_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace sd {

VideoWriter::VideoWriter(std::string directory, VideoWriterOptions options)
    : dir_(std::move(directory)), opt_(std::move(options)) {
  std::filesystem::create_directories(dir_);
}

VideoWriter::~VideoWriter() {
  try {
    Close();
  } catch (...) {
  }
}

void VideoWriter::OpenVideo(const cv::Size& size) {
  namespace fs = std::filesystem;
  struct Choice {
    int api;
    int fourcc;
    const char* ext;
  };
  const Choice choices[] = {
      {cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), ".mp4"},
      {cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), ".avi"},
      {cv::CAP_ANY, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), ".avi"},
  };
  for (const Choice& c : choices) {
    const std::string temp = (fs::path(dir_) / (opt_.name + ".part" + c.ext)).string();
    auto w = std::make_unique<cv::VideoWriter>();
    if (w->open(temp, c.api, c.fourcc, opt_.fps, size, true) && w->isOpened()) {
      video_ = std::move(w);
      temp_path_ = temp;
      final_path_ = (fs::path(dir_) / (opt_.name + c.ext)).string();
      return;
    }
    std::error_code ec;
    fs::remove(temp, ec);
  }
  throw std::runtime_error("VideoWriter: cannot open a video in " + dir_ + " (tried mp4v .mp4 and MJPG .avi)");
}

void VideoWriter::Write(const cv::Mat& frame) {
  if (closed_) throw std::logic_error("VideoWriter::Write after Close");
  if (frame.empty()) throw std::invalid_argument("VideoWriter::Write: empty frame");
  cv::Mat bgr;
  if (frame.channels() == 1)
    cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
  else
    bgr = frame;
  if (frames_ == 0) size_ = bgr.size();
  if (bgr.size() != size_) {
    cv::Mat r;
    cv::resize(bgr, r, size_, 0, 0, cv::INTER_NEAREST);
    bgr = r;
  }
  if (opt_.write_png) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frames_);
    const std::string path = (std::filesystem::path(dir_) / name).string();
    if (!cv::imwrite(path, bgr)) throw std::runtime_error("VideoWriter: cannot write " + path);
  }
  if (opt_.write_video) {
    if (!video_) OpenVideo(size_);
    video_->write(bgr);
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (closed_) return;
  closed_ = true;
  if (!video_) return;
  video_->release();
  video_.reset();
  std::filesystem::rename(temp_path_, final_path_);
  video_path_ = final_path_;
}

}  // namespace sd
