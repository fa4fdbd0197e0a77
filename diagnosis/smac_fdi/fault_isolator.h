// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/smac_fdi/lock_in_health_evaluator.h"
#include "diagnosis/smac_fdi/response_test.h"
#include "fields/field.h"
#include "model/surface_vector.h"

namespace fdisim::diagnosis::smac_fdi {

/// SMAC-FDI fault isolator (Sec. 3.5; Fig. 6 is missing from the text, so the state machine is
/// reconstructed from Sec. 3.4-3.5 and 5):
///  - idle: nothing excited. When ThereIsaFault rises, the groups are put in test order: the
///    groups whose axis residual |LP1(p~)|, |LP1(q~)|, |LP1(r~)| exceeds its threshold (p~ for
///    the aileron group, q~ elevator, r~ rudder) first, by decreasing ratio residual/threshold,
///    then the others by the same ratio (systematic testing: every surface is eventually tried).
///  - testing s: surface s is excited (Sec. 3.3). After `settle_s` of its test, Lambda_s above
///    its threshold for `confirm_s` declares s failed; after `test_s` without, s is healthy and
///    the next surface (the rest of the group, then the next group) is tested; after the last,
///    the order is rebuilt and testing starts again. ThereIsaFault low for `abort_s` ends the
///    search (idle).
///  - declared s: s is isolated and stays excited (the scheme keeps tracking the fault, Sec. 5).
///    The fault is cleared (idle) when ThereIsaFault has been low for `clear_s`, or (optional)
///    when Lambda_s stays below clear_ratio x threshold for `clear_s` (the surface answers again).
/// With `use_verdict` (option, not in the paper) the tested surface's health comes from the
/// lock-in evaluator's verdict instead of Lambda (lock_in_health_evaluator.h): failed declares
/// it at once (the verdict is already a confident decision), healthy passes it, undecided keeps
/// testing up to `verdict_test_s` (then it passes, undecided: no declaration without
/// evidence). A declared fault is also cleared by a healthy verdict held for `clear_s`.
/// With `use_response` (option, not in the paper; the `robust` preset) a group of two or more
/// surfaces is judged by comparing its surfaces' responses (response_test.h), not by Lambda:
/// each surface of the group is tested for `response_test_s` and its rho and se over the test's
/// last ResponseTest::short_window_s (clear of the transient at its start) are kept; when
/// every surface of the group has an estimate not older than `response_valid_s`, the surface
/// s with the least rho is declared if, against every partner p,
///   rho_s + k se_s < response_ratio (rho_p - k se_p)   and   rho_s + k se_s < response_boundary
/// (k = response_confidence): the suspect's failure and its partners' health, both measured.
/// Otherwise testing goes on (the next surface, the next group, a new round). Why: with its
/// partner stuck a healthy surface's Lambda reads above a stuck one's, while its response is
/// larger than when both are healthy (docs/schemes/smac-fdi.md). A group of one surface keeps
/// the Lambda test, and its verdict also needs the surface's own response low: rho + k se of
/// the long window under `response_single_boundary` at the step Lambda confirms (a healthy rudder's
/// Lambda read failed while an aileron was stuck at 7 deg, its response did not); once declared, it
/// is free again when rho - k se exceeds that boundary for `clear_s`. A declared surface of a
/// compared group stays declared until its recovery window's rho - k se exceeds response_ratio x
/// the partners' rho at the declaration for `clear_s` (it answers the excitation as they did), or
/// the alarm has been low for `response_clear_quiet_s`: the verdict holds for as long as the
/// evidence of the fault does. With `experimental.declare_needs_alarm` (tried, not adopted:
/// docs/schemes/smac-fdi.md, "Experimental options") a test declares its surface only at a step
/// where ThereIsaFault is high: the isolation says "this surface is failed now", and the detector
/// is the scheme's judge of "now". A failed verdict (or Lambda confirmed) while the alarm is low
/// keeps the test going (up to its test time), and declares if the alarm returns and the evidence
/// still holds. Why: the lock-in averages up to 20 periods, so its verdict can come from blocks
/// taken during a fault that has already ended (docs/notes/smac-fdi-history.md, phase 8). Measured
/// in the wind scenarios it removes such a verdict but costs right isolations (the normalised alarm
/// is low for much of a real fault).
class FaultIsolator {
 public:
  enum class Mode : std::uint8_t { idle = 0, testing = 1, declared = 2 };

  struct SurfaceSpec {
    int axis = 0;  ///< 0 roll (aileron group), 1 pitch (elevator), 2 yaw (rudder)
    double lambda_threshold_rad = 0.01;  ///< Lambda_i,thresh (Sec. 3.4.4) [rad], > 0
    double test_s = 0.0;  ///< this surface's test_s [s], 0: Params::test_s; else > settle_s
  };

  struct Params {
    double dt_s = 0.02;  ///< [s], > 0
    /// p~, q~, r~ thresholds of Sec. 3.5 (paper: 0.03, 0.2, 0.5) on |LP1| [rad/s], > 0
    Eigen::Vector3d axis_threshold_radps = Eigen::Vector3d(0.03, 0.2, 0.5);
    std::vector<SurfaceSpec> surfaces;  ///< aircraft order
    double settle_s = 0.6;              ///< no failed verdict earlier in a test [s]
    /// Lambda above threshold this long declares the fault [s]. 0.3 s: with 0.1 s a healthy
    /// elevator1's Lambda peak while elevator2 is stuck declared elevator1 (seed 2).
    double confirm_s = 0.3;
    double test_s = 1.6;             ///< a surface passes after this long [s], > settle_s
    double abort_s = 0.4;            ///< ThereIsaFault low this long ends a search [s]
    double clear_s = 0.2;            ///< evidence of recovery this long clears a declared fault [s]
    bool clear_on_lambda = true;     ///< also clear when Lambda_s < clear_ratio x threshold
    double clear_ratio = 0.5;        ///< (0, 1]
    bool use_verdict = false;        ///< health from Input::verdict, not Lambda
    double verdict_test_s = 10.0;    ///< longest test with use_verdict [s], > 0
    bool use_response = false;       ///< health from Input::response (SmacFdi sets it)
    double response_ratio = 0.4;     ///< the suspect's rho under this x its partners' [-], > 0
    double response_boundary = 1.0;  ///< and under this [-], > 0
    double response_confidence = 1.0;       ///< k of rho +- k se [-], >= 0
    double response_test_s = 1.6;           ///< test of one surface of a compared group [s], > 0
    double response_single_boundary = 1.0;  ///< a single group's declaration needs rho under this
    double response_valid_s = 8.0;          ///< a surface's estimate counts this long [s], > 0
    double response_clear_quiet_s = 2.0;    ///< alarm low this long clears a declared fault [s]

    /// Tried and not adopted (docs/schemes/smac-fdi.md, "Experimental options").
    struct Experimental {
      bool declare_needs_alarm = false;  ///< declare only while ThereIsaFault is high
    };
    Experimental experimental;
  };

  struct Input {
    bool fault_detected = false;                                   ///< ThereIsaFault
    Eigen::Vector3d lp1_residual_radps = Eigen::Vector3d::Zero();  ///< LP1(p~, q~, r~)
    model::SurfaceVector lambda_rad;                               ///< Lambda_i [rad]
    /// Lock-in verdict on the surface under test (use_verdict only)
    LockInHealthEvaluator::Verdict verdict = LockInHealthEvaluator::Verdict::undecided;
    /// Rate-response estimates of the surface under test (use_response only)
    ResponseTest::Output response;
  };

  struct Output {
    Mode mode = Mode::idle;
    int surface_under_test = -1;  ///< surface to excite (testing or declared), -1 none
    int isolated_surface = -1;    ///< declared faulty, -1 none
    bool declared_now = false;    ///< the fault was declared at this step
    bool cleared_now = false;     ///< a declared fault was cleared at this step
  };

  explicit FaultIsolator(Params params);  // validates; throws std::invalid_argument

  Output step(const Input& in);

  const Params& params() const { return params_; }
  Mode mode() const { return mode_; }
  /// The current test order (surfaces) and the position in it.
  const std::vector<int>& test_order() const { return order_; }
  int test_position() const { return position_; }
  std::int64_t steps_in_test() const { return in_test_; }

 private:
  /// The declared surface is free again: back to idle, the verdict cleared.
  void clear_verdict(Output& out);
  void build_order(const Eigen::Vector3d& lp1_residual_radps);
  void start_test(int position);
  void next_test(const Eigen::Vector3d& lp1_residual_radps);
  void step_response_test(const Input& in, Output& out);
  /// The surface of `surface`'s group to declare on the kept estimates, -1 none.
  int compare_group(int surface) const;
  bool compared(int surface) const;  ///< use_response and its group has two or more surfaces

  Params params_;
  int n_ = 0;
  std::vector<std::int64_t> surface_test_steps_;  ///< per surface, test_s in steps
  std::int64_t settle_steps_ = 0, confirm_steps_ = 0, test_steps_ = 0, abort_steps_ = 0,
               clear_steps_ = 0, verdict_test_steps_ = 0;
  Mode mode_ = Mode::idle;
  std::vector<int> order_;  ///< reserved at construction
  int position_ = -1;
  int surface_ = -1;
  std::int64_t in_test_ = 0;    ///< steps since the current test began
  std::int64_t above_ = 0;      ///< consecutive steps Lambda above threshold
  std::int64_t quiet_ = 0;      ///< consecutive steps ThereIsaFault low
  std::int64_t recovered_ = 0;  ///< consecutive steps Lambda below the clear level
  // use_response
  std::int64_t response_test_steps_ = 0, valid_steps_ = 0, clear_quiet_steps_ = 0;
  std::int64_t step_ = 0;                     ///< steps since construction
  std::vector<int> group_size_;               ///< per surface, the surfaces on its axis
  std::vector<std::int64_t> estimated_at_;    ///< per surface, step of its kept estimate (-1 none)
  std::vector<ResponseTest::Estimate> kept_;  ///< per surface, its last test's estimate
  double clear_rho_ = 0.0;                    ///< the declared surface answers above this
};

template <class V>
void visit_fields(V& v, FaultIsolator::Params& p) {
  using fields::at_least;
  using fields::positive;
  v.field({"settle_s", "s", "no failed verdict earlier in a test", at_least(0)}, p.settle_s);
  v.field({"confirm_s", "s", "Lambda above threshold this long declares the fault", at_least(0)},
          p.confirm_s);
  v.field({"test_s", "s", "a tested surface passes after this long", positive()}, p.test_s);
  v.field({"abort_s", "s", "ThereIsaFault low this long ends a search", at_least(0)}, p.abort_s);
  v.field({"clear_s", "s", "evidence of recovery this long clears a declared fault", at_least(0)},
          p.clear_s);
  v.field({"lockin_test_s", "s", "longest test with the lock-in (health: lock_in)", positive()},
          p.verdict_test_s);
  v.field({"response_ratio", "",
           "response test: a suspect's rho under this x its partners' declares it", positive()},
          p.response_ratio);
  v.field({"response_boundary", "", "response test: and under this", positive()},
          p.response_boundary);
  v.field({"response_confidence", "", "response test: k of rho +- k se", at_least(0)},
          p.response_confidence);
  v.field({"response_test_s", "s", "response test: test of one surface of a compared group",
           positive()},
          p.response_test_s);
  v.field(
      {"response_single_boundary", "",
       "response test: a one-surface group's Lambda verdict needs its rho under this", positive()},
      p.response_single_boundary);
  v.field(
      {"response_valid_s", "s", "response test: how long a surface's estimate counts", positive()},
      p.response_valid_s);
  v.field({"response_clear_quiet_s", "s",
           "response test: ThereIsaFault low this long clears a declared fault", at_least(0)},
          p.response_clear_quiet_s);
}

/// The isolator's options of the kind's `experimental` group (smac_fdi_config.h).
template <class V>
void visit_fields(V& v, FaultIsolator::Params::Experimental& e) {
  v.field({"declare_needs_alarm", "", "declare only while ThereIsaFault is high"},
          e.declare_needs_alarm);
}

}  // namespace fdisim::diagnosis::smac_fdi
