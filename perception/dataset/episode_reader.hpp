// EpisodeReader: opens one episode file of the driving dataset (docs/dataset.md), checks it
// (format and version, the `complete` mark, every per-frame dataset present with the frame
// count and the shapes of the attributes) and reads frames by index. Any problem is a
// DatasetError naming the file and what is wrong, never a crash.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/dataset_frame.hpp"

namespace sd {

class EpisodeReader {
 public:
  explicit EpisodeReader(std::string path);  // throws DatasetError
  ~EpisodeReader();
  EpisodeReader(const EpisodeReader&) = delete;
  EpisodeReader& operator=(const EpisodeReader&) = delete;

  const EpisodeMeta& meta() const { return meta_; }
  std::int64_t frames() const { return meta_.frames; }
  const std::string& path() const { return path_; }

  // Reads frame `i` (0 <= i < frames()). Throws DatasetError when the data are unreadable
  // (checksum or decompression error). `with_bev` / `with_cameras` false skip those parts.
  void Read(std::int64_t i, DatasetFrame& frame, bool with_bev = true, bool with_cameras = true) const;
  // The red-light labels of all frames (cheap: one small dataset).
  std::vector<std::uint8_t> RedLightLabels() const;

 private:
  struct Impl;
  std::string path_;
  EpisodeMeta meta_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sd
