// SPDX-License-Identifier: MIT
#include "components/record/record_replay.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace fdisim::record {
namespace {

// One CSV file read line by line, its fields split in place (the recorder's fields never
// hold a comma).
class CsvRows {
 public:
  explicit CsvRows(const std::string& path) : path_(path), in_(path) {
    if (!in_ || !std::getline(in_, line_)) throw std::runtime_error(path + ": cannot read");
    split();
    header_ = fields_;
  }

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header_.size(); ++i) {
      if (header_[i] == name) return i;
    }
    throw std::runtime_error(path_ + ": no column '" + name + "'");
  }

  bool next() {
    if (!std::getline(in_, line_)) return false;
    split();
    if (fields_.size() != header_.size()) {
      throw std::runtime_error(path_ + ": a row of " + std::to_string(fields_.size()) +
                               " fields under a header of " + std::to_string(header_.size()));
    }
    return true;
  }

  double number(std::size_t column) const {
    const std::string& text = fields_[column];
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') {
      throw std::runtime_error(path_ + ": '" + text + "' is not a number");
    }
    return v;
  }

  std::int64_t integer(std::size_t column) const {
    const std::string& text = fields_[column];
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0') {
      throw std::runtime_error(path_ + ": '" + text + "' is not an integer");
    }
    return v;
  }

 private:
  void split() {
    fields_.clear();
    std::size_t start = 0;
    for (std::size_t comma; (comma = line_.find(',', start)) != std::string::npos;
         start = comma + 1) {
      fields_.push_back(line_.substr(start, comma - start));
    }
    fields_.push_back(line_.substr(start));
  }

  std::string path_;
  std::ifstream in_;
  std::string line_;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
};

}  // namespace

bool replay_recorded_files(const std::string& dir, std::int64_t dt_ns,
                           const std::vector<std::string>& diagnosers, RecordSink& sink) {
  const std::string state_path = dir + "/" + kAircraftStateFile;
  if (!std::ifstream(state_path)) return false;
  CsvRows state(state_path);
  const std::size_t step = state.column("step");
  const std::size_t altitude = state.column("altitude_m");
  const std::size_t airspeed = state.column("airspeed_mps");
  const std::size_t roll = state.column("roll_rad");
  const std::size_t yaw = state.column("yaw_rad");
  const std::size_t pitch = state.column("pitch_rad");
  while (state.next()) {
    const std::int64_t k = state.integer(step);
    sink.flight(k, k * dt_ns, state.number(altitude), state.number(airspeed), state.number(roll),
                state.number(yaw), state.number(pitch));
  }
  for (const std::string& name : diagnosers) {
    CsvRows rows(dir + "/" + diagnosis_file(name));
    const std::size_t d_step = rows.column("step");
    const std::size_t detected = rows.column("fault_detected");
    const std::size_t isolated = rows.column("isolated");
    while (rows.next()) {
      const std::int64_t k = rows.integer(d_step);
      sink.verdict(name, k, k * dt_ns, rows.integer(detected) != 0,
                   static_cast<int>(rows.integer(isolated)));
    }
  }
  return true;
}

}  // namespace fdisim::record
