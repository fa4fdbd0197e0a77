// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fdisim::record {

/// Writes one CSV file fast: a large buffer, numbers by std::to_chars (shortest text that
/// reads back to the same double, so recorded values are exact). The buffer is flushed at
/// least every 0.25 s of wall time (checked every 32 rows), so that a reader of a running run
/// (`fdisim view`, docs/VIEW.md) sees the rows within a second; the bytes are the same.
class CsvWriter {
 public:
  /// Creates (truncates) the file and writes the header row. Throws std::runtime_error.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Starts a row with the time (exact decimal seconds from integer ns) and the step.
  void begin_row(std::int64_t t_ns, std::int64_t step);
  void add(double value);
  void add(std::int64_t value);
  /// A text field as is: for names (letters, digits, '_' and '-'), which need no quoting.
  void add(const std::string& text);
  void end_row();
  /// Flushes and closes; throws if anything failed to reach the disk.
  void close();

 private:
  void field_separator();
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::string line_;
  std::uint32_t rows_ = 0;
  std::chrono::steady_clock::time_point flushed_at_ = std::chrono::steady_clock::now();
};

/// "12.345" for 12345000000 ns: exact, no trailing zeros.
std::string format_seconds(std::int64_t t_ns);

}  // namespace fdisim::record
