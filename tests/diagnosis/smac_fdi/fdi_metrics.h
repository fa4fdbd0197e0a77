// SPDX-License-Identifier: MIT
#pragma once

// Detection, isolation and removal delays and false alarms of one SMAC-FDI run, from the
// diagnoser's samples and the plant's ground truth at the same steps.
//
// Definitions (times of diagnoser samples, fault window [start, end) from the ground truth):
//  - detection_delay_s: first sample at or after start with fault_detected, minus start
//    (a flag still high from an earlier fault counts); none if not before end.
//  - isolation_delay_s: first sample at or after start with isolated_surface == the faulty
//    surface, minus start; none if not before end.
//  - isolated_as: the first surface declared (isolated_surface != -1) at or after start and
//    before end, -1 if none. isolated_as != surface is a misisolation.
//  - removal_delay_s: first sample at or after end with isolated_surface != the faulty
//    surface, minus end (only when the fault was isolated); none if never.
//  - false_alarms: rising edges of fault_detected, and declarations (isolated_surface turning
//    from -1 to a surface), at samples where no ground-truth fault is active.

#include <cstdint>
#include <optional>
#include <vector>

namespace fdisim::testing {

struct FdiSample {
  double t_s = 0.0;
  std::uint32_t truth_mask = 0;  ///< bit i: surface i faulty
  bool fault_detected = false;
  int isolated_surface = -1;
};

struct FaultWindow {
  int surface = -1;
  double start_s = 0.0, end_s = 0.0;
};

struct FaultResult {
  FaultWindow fault;
  std::optional<double> detection_delay_s, isolation_delay_s, removal_delay_s;
  int isolated_as = -1;
};

struct RunResult {
  std::vector<FaultResult> faults;
  std::vector<double> false_alarm_times_s;
};

inline RunResult evaluate(const std::vector<FdiSample>& samples,
                          const std::vector<FaultWindow>& windows) {
  RunResult r;
  for (const FaultWindow& w : windows) {
    FaultResult f;
    f.fault = w;
    bool isolated_correctly = false;
    for (const FdiSample& s : samples) {
      if (s.t_s >= w.start_s && s.t_s < w.end_s) {
        if (!f.detection_delay_s && s.fault_detected) f.detection_delay_s = s.t_s - w.start_s;
        if (f.isolated_as < 0 && s.isolated_surface >= 0) f.isolated_as = s.isolated_surface;
        if (!f.isolation_delay_s && s.isolated_surface == w.surface) {
          f.isolation_delay_s = s.t_s - w.start_s;
          isolated_correctly = true;
        }
      }
      if (isolated_correctly && s.t_s >= w.end_s && !f.removal_delay_s &&
          s.isolated_surface != w.surface) {
        f.removal_delay_s = s.t_s - w.end_s;
      }
    }
    r.faults.push_back(f);
  }
  bool detected_before = false;
  int isolated_before = -1;
  for (const FdiSample& s : samples) {
    if (s.truth_mask == 0) {
      const bool detection_edge = s.fault_detected && !detected_before;
      const bool declaration_edge = s.isolated_surface >= 0 && isolated_before < 0;
      if (detection_edge || declaration_edge) r.false_alarm_times_s.push_back(s.t_s);
    }
    detected_before = s.fault_detected;
    isolated_before = s.isolated_surface;
  }
  return r;
}

}  // namespace fdisim::testing
