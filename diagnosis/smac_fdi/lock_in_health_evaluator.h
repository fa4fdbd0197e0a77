// SPDX-License-Identifier: MIT
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/smac_fdi/turn_rate_model.h"
#include "fields/field.h"

namespace fdisim::diagnosis::smac_fdi {

/// Turbulence-robust actuator health evaluation (an option next to the paper's AHE, Sec. 3.4;
/// not in the paper). While surface i is excited with delta_s = A sin(omega t) (Eq. 14), the
/// caller feeds per step, on the axis of i's group:
///   response  e(k) = y(k) - y(k-1) - Ts f(y(k-1), u(k-1))   the model's one-step equation
///             error with the measured rates y and everything sent, u = delta_c + delta_s (Eq. 1);
///   regressor r(k) = Ts [f(y, u) - f(y, u with u_i = 0)](k-1)  surface i's share of the model's
///             prediction; partner regressor r_p(k), the same for the other surfaces of i's group.
/// A stuck surface's commanded deflection (command + excitation) does not act: if i is stuck,
/// e ~ -r at the excitation frequency (the paper's Eq. 15-16: a failed excited actuator puts a
/// sinusoid of known frequency and phase into the residual); if its partner is, e ~ -r_p (the
/// loop's reaction to the excitation, commanded to the partner, is missing). So
///   e ~ -phi r - phi_p r_p + w,   phi the missing fraction of i's modelled moment (0 healthy,
/// 1 stuck). Both are estimated by synchronous demodulation (lock-in) at omega over whole
/// excitation periods ("blocks", each detrended): E_m, B_m, Bp_m = (2/P) sum x e^{-j omega t}.
/// The block means (coherent average; the excitation, identical in every block, is the
/// instrument, so the loop's reaction to turbulence inside r does not bias phi) give one
/// complex equation for the two real unknowns: mean E = -phi mean B - phi_p mean Bp (phi alone
/// without a partner). Its standard deviation is the jackknife over the blocks, widened by
/// sqrt(dof / (dof - 2)) (Student-t, dof = M - 1). Turbulence is broadband, the excitation a
/// pure tone: the spread falls as 1/sqrt(M).
/// Verdict after at least `min_blocks`: failed if phi - z sigma > `failed_fraction`, healthy
/// if phi + z sigma < `failed_fraction`, else undecided (the caller keeps testing: the paper's
/// advice for wind, Sec. 4, "enlarge the time allowed to the FDI system to make a decision").
/// Only the last `max_blocks` blocks count (a sliding window while a declared fault is tracked).
class LockInHealthEvaluator {
 public:
  static constexpr int kMaxPeriodSteps = 1000;
  enum class Verdict : int { undecided = 0, healthy = 1, failed = 2 };

  struct Params {
    double dt_s = 0.02;                                 ///< [s], > 0
    double omega_radps = 2.0 * 3.14159265358979323846;  ///< excitation frequency: a whole
                                                        ///< number (4..1000) of steps per period
    double settle_s = 0.5;         ///< samples of a test before the first block [s], >= 0
    int min_blocks = 5;            ///< >= 2
    int max_blocks = 20;           ///< >= min_blocks
    double failed_fraction = 0.5;  ///< phi threshold, in (0, 1)
    double z = 2.0;                ///< margin in standard deviations, > 0
    double partner_ridge = 0.05;   ///< shrinkage of phi_p (see solve()), >= 0
  };

  struct Input {
    int surface = -1;                ///< surface under test, -1 none (a change restarts the test)
    double response = 0.0;           ///< e(k) [rad/s]
    double regressor = 0.0;          ///< r(k) [rad/s]
    bool has_partner = false;        ///< i's group has other surfaces
    double partner_regressor = 0.0;  ///< r_p(k) [rad/s]
  };

  struct Output {
    int surface = -1;
    int blocks = 0;                         ///< blocks in the estimate
    double missing_fraction = 0.0;          ///< phi^ [-] (0 without a block)
    double partner_missing_fraction = 0.0;  ///< phi_p^ [-]
    double sigma = 0.0;                     ///< its standard deviation, widened [-]
    Verdict verdict = Verdict::undecided;
  };

  explicit LockInHealthEvaluator(Params params);  // validates; throws std::invalid_argument

  Output step(const Input& in);

  const Params& params() const { return params_; }
  int period_steps() const { return period_; }
  const Output& last() const { return last_; }

 private:
  void finish_block();
  void estimate();
  /// phi, phi_p from the blocks' means, leaving block `skip` out (-1: none); false if singular.
  bool solve(int skip, double& phi, double& phi_p) const;

  Params params_;
  int period_ = 0;
  std::int64_t settle_steps_ = 0;
  std::vector<std::complex<double>> ref_;         ///< e^{-j omega m dt}, m = 0..P-1
  std::vector<double> e_, r_, rp_;                ///< the current block's samples
  std::vector<std::complex<double>> E_, B_, Bp_;  ///< ring of finished blocks
  bool has_partner_ = false;
  int ring_head_ = 0, ring_count_ = 0;
  int surface_ = -1;
  std::int64_t in_test_ = 0;
  Output last_;
};

/// The lock-in's input of step k for surface `surface` on axis `axis` (0 p, 1 q, 2 r), from the
/// model (Eq. 1), the measured rates of k-1 and k, and the air data and deflections sent at k-1.
/// Fills Input::response, regressor and (for the surfaces set in `partners`, i's group
/// without i) partner_regressor (see the class comment).
LockInHealthEvaluator::Input lock_in_sample(const TurnRateModel& model, double dt_s, int surface,
                                            int axis, const std::vector<int>& partners,
                                            const Eigen::Vector3d& previous_gyro_radps,
                                            const AirInput& previous_air,
                                            const model::SurfaceVector& previous_u_rad,
                                            const Eigen::Vector3d& gyro_radps);

template <class V>
void visit_fields(V& v, LockInHealthEvaluator::Params& p) {
  using fields::at_least;
  using fields::positive;
  v.field({"lockin_settle_s", "s", "samples of a test before the first block", at_least(0)},
          p.settle_s);
  v.field({"lockin_min_blocks", "", "blocks before a verdict", at_least(2)}, p.min_blocks);
  v.field({"lockin_max_blocks", "", "blocks kept", at_least(2)}, p.max_blocks);
  v.field({"lockin_failed_fraction", "", "phi threshold: failed above it", positive()},
          p.failed_fraction);
  v.field({"lockin_z", "", "margin in standard deviations", positive()}, p.z);
  v.field({"lockin_partner_ridge", "", "shrinkage of the partner's phi_p", at_least(0)},
          p.partner_ridge);
}

}  // namespace fdisim::diagnosis::smac_fdi
