// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "diagnosis/diagnoser.h"
#include "diagnosis/sfdi/decimator.h"
#include "diagnosis/sfdi/sfdi_observer.h"

namespace fdisim::diagnosis::sfdi {

/// The SFDI observer as a simulator diagnoser (diagnosis::Diagnoser). Stepped at the base
/// rate; a Decimator averages `decimation` base-rate samples (sensor readings, the plant's
/// surface positions and throttle) and the observer steps once per period (its dt). Between
/// observer steps the verdict and signals hold. Targets are the sensor channels of SFDI Eq. (5)
/// by the simulator's names: airspeed, alpha, beta, p, q, r, ax, ay, az.
class SfdiDiagnoser final : public Diagnoser {
 public:
  struct Params {
    SfdiObserver::Params observer;
    int decimation = 20;  ///< base steps per observer step: observer.dt_s / base dt
  };

  explicit SfdiDiagnoser(Params params);  // validates (decimation >= 1), builds the observer
  /// Its targets and signals: the same for every Params (the observer's outputs are fixed).
  static DiagnoserNames names(const Params& params);

  const std::vector<std::string>& target_names() const override { return targets_; }
  /// weighted.<ch> (L_i r_bar_i), residual.<ch> (integrator outputs, KF: y_hat - y_m),
  /// filtered.<ch> (10-point moving average), x_hat.<state> (u v w p q r roll pitch, the
  /// observer's estimate), threshold, armed, valid, diverged.
  const std::vector<std::string>& signal_names() const override { return signals_; }
  void step(const Observation& in, Verdict& out) override;

  const SfdiObserver& observer() const { return observer_; }
  /// True once the observer is past its warm-up (the samples the threshold tuning uses).
  bool armed() const { return observer_.output().steps > observer_.params().warmup_steps; }

 private:
  void fill(Verdict& out) const;

  SfdiObserver observer_;
  Decimator decimator_;
  std::vector<std::string> targets_, signals_;
};

}  // namespace fdisim::diagnosis::sfdi
