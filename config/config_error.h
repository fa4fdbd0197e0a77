// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace fdisim::config {

/// A configuration file that cannot be used: where (file, line, column, key path) and why.
/// what() reads "file:line:column: key.path: message"; parts that are unknown are left out
/// (line 0 = no position, e.g. a file that cannot be opened).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, std::string key, std::string message);
  /// An error about the file as a whole (no position, no key).
  ConfigError(std::string file, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }                       ///< 1-based; 0 if unknown
  int column() const { return column_; }                   ///< 1-based; 0 if unknown
  const std::string& key() const { return key_; }          ///< e.g. "components.sensors.noise"
  const std::string& message() const { return message_; }  ///< without the location

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

}  // namespace fdisim::config
