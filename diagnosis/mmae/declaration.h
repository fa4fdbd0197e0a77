// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>

namespace fdisim::diagnosis {

/// When a bank "declares" a failure (the thesis leaves it to the figures; Rupp Sec. 3.6 needs
/// it to bring level 1 on line). With p the hypothesis probabilities and nf the no-failure
/// index:
/// - fault detected: 1 - p_nf > detect_threshold on `dwell_steps` consecutive steps;
/// - hypothesis k declared: k != nf is the most probable failure hypothesis and
///   p_k > isolate_threshold on `dwell_steps` consecutive steps (the same k on each);
/// - no failure confirmed (to back out of a level): p_nf > isolate_threshold for the dwell.
/// A declaration lasts while its condition holds; once it fails the dwell starts again.
/// With `hold` (ours, issue 22) the verdict is held instead: a declared hypothesis stays
/// declared (and the fault detected) until another one is declared by the rule above, or no
/// failure is confirmed for `release_dwell_steps` consecutive steps. The explicit "no fault"
/// verdict, which a healthy flight keeps from the start, is left only for a declaration or
/// when the detection condition has held for `release_dwell_steps` (not `dwell_steps`):
/// leaving a verdict takes as long in both directions.
struct DeclarationParams {
  double detect_threshold = 0.5;   ///< on the total failure probability, in (0, 1)
  double isolate_threshold = 0.8;  ///< on one hypothesis, in [0.5, 1) so that it is unique
  int dwell_steps = 10;            ///< consecutive steps, >= 1 (10 steps = 0.05 s at 200 Hz)
  bool hold = false;               ///< hold a verdict until it is replaced or released
  int release_dwell_steps = 200;   ///< with hold: no failure confirmed this long releases it
};

/// Throws std::invalid_argument naming the field if out of range.
void validate(const DeclarationParams& params);

class Declaration {
 public:
  Declaration(DeclarationParams params, int nf);

  void step(const Eigen::VectorXd& p);
  /// Start as if `declared` (or nothing, -1) had just been held for the dwell.
  void reset(int declared);

  bool fault_detected() const {
    return held_ >= 0 ||
           detect_run_ >= (params_.hold ? params_.release_dwell_steps : params_.dwell_steps);
  }
  int declared() const {
    if (params_.hold) return held_;
    return run_ >= params_.dwell_steps ? candidate_ : -1;
  }
  bool no_failure_confirmed() const { return nf_run_ >= params_.dwell_steps; }

 private:
  DeclarationParams params_;
  int nf_;
  int candidate_ = -1;
  int run_ = 0;
  int detect_run_ = 0;
  int nf_run_ = 0;
  int held_ = -1;  ///< the held verdict (hold only), -1 none
};

}  // namespace fdisim::diagnosis
