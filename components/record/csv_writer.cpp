// SPDX-License-Identifier: MIT
#include "components/record/csv_writer.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace fdisim::record {

std::string format_seconds(std::int64_t t_ns) {
  const bool negative = t_ns < 0;
  const std::uint64_t magnitude =
      negative ? 0 - static_cast<std::uint64_t>(t_ns) : static_cast<std::uint64_t>(t_ns);
  std::string text = (negative ? "-" : "") + std::to_string(magnitude / 1'000'000'000ull);
  std::uint64_t fraction = magnitude % 1'000'000'000ull;
  if (fraction != 0) {
    char digits[10];
    std::snprintf(digits, sizeof digits, "%09llu", static_cast<unsigned long long>(fraction));
    std::string f(digits);
    f.erase(f.find_last_not_of('0') + 1);
    text += "." + f;
  }
  return text;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), buffer_(1 << 16) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": cannot create file: " + std::strerror(errno));
  std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
  line_ = "t_s,step";
  for (const std::string& c : columns) line_ += "," + c;
  line_ += "\n";
  std::fwrite(line_.data(), 1, line_.size(), file_);
  std::fflush(file_);  // the header at once: a viewer of the running run sees the columns
  line_.reserve(1024);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::begin_row(std::int64_t t_ns, std::int64_t step) {
  line_ = format_seconds(t_ns);
  line_ += ',';
  line_ += std::to_string(step);
}

void CsvWriter::add(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  line_ += ',';
  line_.append(text, result.ptr);
}

void CsvWriter::add(std::int64_t value) {
  line_ += ',';
  line_ += std::to_string(value);
}

void CsvWriter::add(const std::string& text) {
  line_ += ',';
  line_ += text;
}

void CsvWriter::end_row() {
  line_ += '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
  if (++rows_ % 8 == 0) {
    const auto now = std::chrono::steady_clock::now();
    if (now - flushed_at_ >= std::chrono::milliseconds(250)) {
      std::fflush(file_);
      flushed_at_ = now;
    }
  }
}

void CsvWriter::close() {
  if (!file_) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace fdisim::record
