// EpisodeLog: OUT/episodes.jsonl, the record of a batch run that every summary is rebuilt
// from. Line 1 is a header ({"header": {"fingerprint": ..., "run": ...}}); each further line
// is one finished episode (EpisodeToJson), appended and fsynced as soon as the episode ends,
// so the cost of recording an episode does not grow with the run and a crash of this process
// loses no finished episode. A torn last line (the process died while writing it) is ignored
// when the log is read back; a bad line before the last is refused.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sd {

struct EpisodeLogContents {
  nlohmann::json header;                 // the object under "header" of line 1
  std::vector<nlohmann::json> episodes;  // the complete episode lines, in order
  bool torn_tail = false;                // a partial last line was ignored
};

class EpisodeLog {
 public:
  explicit EpisodeLog(std::string path) : path_(std::move(path)) {}
  ~EpisodeLog();
  EpisodeLog(const EpisodeLog&) = delete;
  EpisodeLog& operator=(const EpisodeLog&) = delete;

  // Replaces the file by one holding `header` and `episodes` (atomically), then keeps it open
  // for Append.
  void Start(const nlohmann::json& header, const std::vector<nlohmann::json>& episodes);
  // Appends one episode line and fsyncs it (RuntimeFailure when the disk refuses).
  void Append(const nlohmann::json& episode);
  // Reads the file back (ConfigError naming it and the line when it cannot be parsed).
  static EpisodeLogContents Read(const std::string& path);

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace sd
