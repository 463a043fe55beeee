// EpisodeWriter: writes one episode of the driving dataset as one HDF5 file (layout in
// docs/dataset.md): per-frame datasets growing along axis 0, chunked, deflate-compressed and
// checksummed; the episode's constants as attributes; its route under /route. The file is
// written as `<path>.tmp` and renamed to `path` only by Finish, so a crash never leaves a
// file that looks complete. Files are bit-reproducible (no modification times).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "perception/dataset/dataset_frame.hpp"

namespace sd {

struct EpisodeWriterOptions {
  int bev_deflate = 4;                 // deflate level of the BEV (0-9; 0 = uncompressed)
  int small_deflate = 4;               // deflate level of the small per-frame series
  std::uint64_t small_chunk = 256;     // rows per chunk of the small series
  std::uint64_t jpeg_chunk = 1 << 16;  // bytes per chunk of the concatenated JPEGs
};

class EpisodeWriter {
 public:
  // Creates `path + ".tmp"` (replacing a stale one). `meta` gives the static attributes and the
  // route; the camera count and BEV shape every frame must match.
  EpisodeWriter(std::string path, const EpisodeMeta& meta, EpisodeWriterOptions options = {});
  // Without Finish: closes and deletes the temporary file.
  ~EpisodeWriter();
  EpisodeWriter(const EpisodeWriter&) = delete;
  EpisodeWriter& operator=(const EpisodeWriter&) = delete;

  // Appends one frame (throws std::invalid_argument when its shapes disagree with meta).
  void Append(const DatasetFrame& frame);
  // Writes the closing attributes of `meta` (frames, truncated, end, red_light_frames), flushes,
  // fsyncs and renames the file to its final name. `meta.frames` is set from the appended frames.
  void Finish(EpisodeMeta meta);
  // Closes the temporary file and leaves it behind unfinished, as a crash would (tests).
  void Abandon();

  std::int64_t frames() const { return frames_; }
  const std::string& path() const { return path_; }
  std::string temp_path() const { return path_ + ".tmp"; }

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
  std::int64_t frames_ = 0, red_light_frames_ = 0;
  bool finished_ = false;
};

// The file format's name and version (root attributes `format`, `format_version`).
constexpr const char* kDatasetFormatName = "sumodrive-driving-dataset";
constexpr int kDatasetFormatVersion = 1;

}  // namespace sd
