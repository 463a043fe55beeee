// VideoWriter: writes a stream of BGR frames into a directory, as numbered PNGs
// (frame_00000.png, ...) and/or one video (mp4v .mp4 through FFmpeg, or MJPG .avi when that
// cannot be opened). The video is written under a temporary name and renamed on Close, so a
// finished file is never half-written.
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

namespace cv {
class VideoWriter;
}

namespace sd {

struct VideoWriterOptions {
  double fps = 10.0;           // frames per second of the video
  bool write_png = true;       // frame_%05d.png per frame
  bool write_video = true;     // <name>.mp4 (or .avi)
  std::string name = "video";  // video file stem
};

class VideoWriter {
 public:
  // Creates `directory` (and parents) if needed.
  explicit VideoWriter(std::string directory, VideoWriterOptions options = {});
  ~VideoWriter();  // calls Close()
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends a CV_8UC3 (or CV_8UC1) frame; later frames are resized to the first one's size.
  void Write(const cv::Mat& frame);
  // Finishes the video and renames it to its final name. Idempotent.
  void Close();

  int frames() const { return frames_; }
  // Final video path ("" until Close succeeded, or when no video is written).
  const std::string& video_path() const { return video_path_; }
  const std::string& directory() const { return dir_; }

 private:
  void OpenVideo(const cv::Size& size);

  std::string dir_;
  VideoWriterOptions opt_;
  std::unique_ptr<cv::VideoWriter> video_;
  std::string temp_path_, final_path_, video_path_;
  cv::Size size_;
  int frames_ = 0;
  bool closed_ = false;
};

}  // namespace sd
