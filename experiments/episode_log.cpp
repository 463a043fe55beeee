#include "experiments/episode_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/atomic_file.hpp"

namespace sd {
using nlohmann::json;

EpisodeLog::~EpisodeLog() {
  if (fd_ >= 0) close(fd_);
}

void EpisodeLog::Start(const json& header, const std::vector<json>& episodes) {
  std::string text = json{{"header", header}}.dump() + "\n";
  for (const json& e : episodes) text += e.dump() + "\n";
  WriteFileAtomic(path_, text);
  if (fd_ >= 0) close(fd_);
  fd_ = open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw RuntimeFailure("cannot open " + path_ + " to append: " + std::strerror(errno));
}

void EpisodeLog::Append(const json& episode) {
  const std::string line = episode.dump() + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw RuntimeFailure("cannot append to " + path_ + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (fsync(fd_) != 0) throw RuntimeFailure("cannot fsync " + path_ + ": " + std::strerror(errno));
}

EpisodeLogContents EpisodeLog::Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EpisodeLogContents c;
  std::size_t pos = 0;
  for (int line = 1; pos < text.size(); ++line) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {  // no newline: the process died while writing it
      c.torn_tail = true;
      break;
    }
    json j;
    try {
      j = json::parse(text.substr(pos, end - pos));
    } catch (const json::exception& e) {
      throw ConfigError(path, "line " + std::to_string(line), std::string("not a JSON object: ") + e.what(),
                        "delete the folder or run without --resume");
    }
    if (line == 1 && !(j.is_object() && j.contains("header")))
      throw ConfigError(path, "line 1", "expected the run's header", "delete the folder or run without --resume");
    if (line == 1)
      c.header = j["header"];
    else
      c.episodes.push_back(std::move(j));
    pos = end + 1;
  }
  return c;
}

}  // namespace sd
