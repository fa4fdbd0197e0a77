// SPDX-License-Identifier: MIT
#include "config/config_error.h"

#include <utility>

namespace fdisim::config {
namespace {

std::string format(const std::string& file, int line, int column, const std::string& key,
                   const std::string& message) {
  std::string text = file;
  if (line > 0) {
    text += ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  text += ": ";
  if (!key.empty()) text += key + ": ";
  return text + message;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key,
                         std::string message)
    : std::runtime_error(format(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      message_(std::move(message)) {}

ConfigError::ConfigError(std::string file, std::string message)
    : ConfigError(std::move(file), 0, 0, "", std::move(message)) {}

}  // namespace fdisim::config
