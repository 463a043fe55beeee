// DatasetError: a driving-dataset file that cannot be read as the format says (missing,
// truncated, corrupt, another format version). It names the file and what is wrong, so a
// reader can report the file and skip it; the command-line program exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace sd {

class DatasetError : public std::runtime_error {
 public:
  DatasetError(std::string file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(std::move(file)) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace sd
