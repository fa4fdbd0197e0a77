// SPDX-License-Identifier: MIT
#include "app/run/output_estimate.h"

#include <cstdio>
#include <stdexcept>

namespace fdisim::run {
namespace {

// A double as the CSV writer prints it (shortest round trip, up to 17 digits, sign, exponent)
// and its comma: an upper-side figure, so the estimate errs on the large side.
constexpr std::uint64_t kBytesPerValue = 20;
// Diagnosers' signals are at most 48 (msg::Diagnosis); their files also hold t_s, step,
// fault_detected, isolated, under_test and truth_target.
constexpr std::uint64_t kDiagnosisColumns = 6 + 48;

}  // namespace

OutputEstimate estimate_output(const config::Scenario& s) {
  OutputEstimate e;
  if (!s.recorder.enabled) return e;
  const std::int64_t steps = s.steps() + 1;
  const std::int64_t n = static_cast<std::int64_t>(s.aircraft.surfaces.size());
  const std::int64_t extra = static_cast<std::int64_t>(s.sensors.extra.size());
  e.periodic_rows = (steps + s.recorder.rate_divider - 1) / s.recorder.rate_divider;
  // t_s and step in each of the 8 files: aircraft_state 23, sensor_readings 13,
  // surface_deflections and actuator_commands n + 1 each, fault_truth 3n + 1; the optional ones
  // as if all were there: redundant readings `extra`, sensor_fault_truth 2 (13 + extra) + 1,
  // wind 13.
  const std::int64_t periodic_columns =
      2 * 8 + 23 + 13 + 2 * (n + 1) + (3 * n + 1) + extra + 2 * (13 + extra) + 1 + 13;
  for (const config::DiagnoserSpec& d : s.diagnosers) {
    e.diagnosis_rows += (steps + d.rate_divider - 1) / d.rate_divider;
  }
  e.bytes = kBytesPerValue * (static_cast<std::uint64_t>(e.periodic_rows) *
                                  static_cast<std::uint64_t>(periodic_columns) +
                              static_cast<std::uint64_t>(e.diagnosis_rows) * kDiagnosisColumns);
  return e;
}

std::string human_bytes(std::uint64_t bytes) {
  char text[32];
  const double b = static_cast<double>(bytes);
  if (b >= 1e9) {
    std::snprintf(text, sizeof text, "%.1f GB", b / 1e9);
  } else {
    std::snprintf(text, sizeof text, "%.0f MB", b / 1e6);
  }
  return text;
}

void refuse_large_output(const config::Scenario& s, bool allow_large, std::uint64_t limit_bytes) {
  const OutputEstimate e = estimate_output(s);
  if (allow_large || e.bytes <= limit_bytes) return;
  throw std::invalid_argument(
      s.source_path + ": the run would write about " + human_bytes(e.bytes) + " (" +
      std::to_string(e.periodic_rows) + " rows per recorded file, " +
      std::to_string(e.diagnosis_rows) + " diagnosis rows), above the limit of " +
      human_bytes(limit_bytes) +
      ": raise components.recorder.rate_divider, shorten duration_s or lower base_rate_hz, or "
      "pass --allow-large to write it anyway");
}

}  // namespace fdisim::run
