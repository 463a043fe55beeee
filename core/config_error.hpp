// ConfigError: the one exception type for configuration and input errors.
// It carries the file, the key (or line) and a hint on how to fix it; the
// command-line program turns it into a message on stderr and exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace sd {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string key, std::string problem, std::string hint = "");

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }
  const std::string& hint() const { return hint_; }

 private:
  std::string file_, key_, problem_, hint_;
};

}  // namespace sd
