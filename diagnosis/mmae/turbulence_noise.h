// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "diagnosis/mmae/model_variants.h"
#include "model/wind_model.h"
#include "numerics/linear_model.h"

namespace fdisim::diagnosis {

/// Dryden turbulence in a bank's model (ours, issue 22): what the filters add to their process
/// and measurement noise so that a healthy flight in turbulence matches the no-failure filter.
struct TurbulenceNoise {
  Eigen::MatrixXd process;      ///< n x n, added to G Rv G' each step (normalised states)
  Eigen::MatrixXd measurement;  ///< p x p, added to R_r (normalised outputs)
};

/// Derived (not in Rupp; as SFDI's turbulence_noise): the bank's u, v, w are taken as the
/// air-relative velocity, which the air data measure; about a wings-level trim the Coriolis
/// terms' dependence on the gust is of second order, so a gust component x_g enters as
/// -d(x_g)/dt. Each is first-order Markov of rms sigma and tau = L / V (MIL-F-8785C low
/// altitude at the trim), so -d(x_g)/dt is white of intensity 2 sigma^2 / tau. The roll gust
/// p_g (tau = 4 b / (pi V)) enters through the damping, the column a_p of A for p, as white of
/// intensity 2 sigma_p^2 tau. Per step of ts, normalised: Tx^-1 Qc Tx^-1 ts. The measurement
/// part is zero (air data read u, v, w; gyros the inertial rates). States found by name
/// (u_mps, v_mps, w_mps, p_radps); a model without them gets no term for them.
TurbulenceNoise turbulence_noise(const numerics::LinearModel& physical,
                                 const Normalization& normalization,
                                 const model::DrydenIntensity& dryden, double airspeed_mps,
                                 double wingspan_m, double ts_s);

/// Adds `t` to a filter's noise: Gv <- [Gv I], Rv <- diag(Rv, t.process), Rr <- Rr +
/// t.measurement (either empty: that part unchanged). Throws std::invalid_argument on sizes.
void add_turbulence(const TurbulenceNoise& t, Eigen::MatrixXd& Gv, Eigen::MatrixXd& Rv,
                    Eigen::MatrixXd& Rr);

/// The low-altitude MIL-F-8785C intensity of turbulence of mean wind speed W20 at an altitude
/// (model::WindModel::intensity).
model::DrydenIntensity dryden_intensity(double w20_mps, double altitude_m, double wingspan_m);

}  // namespace fdisim::diagnosis
