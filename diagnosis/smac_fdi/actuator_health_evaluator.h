// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "fields/field.h"
#include "model/surface_vector.h"
#include "numerics/low_pass.h"

namespace fdisim::diagnosis::smac_fdi {

/// SMAC-FDI actuator health evaluator (Sec. 3.4, Fig. 5), one channel per surface i:
///   Lambda_i(k) = LP_i3( | delta_s,i(k - lambda_i) + [c_i - cbar_i](k) | )      Eq. (17)
/// with cbar_i = LP_i1(c_i) the mean-tracking filter (Eqs. 18-19) and c_i the control signal the
/// channel watches. In the paper c_i = delta_c,i, the flight controller's command of surface i.
/// Here c_i = sum_j w_ij delta_c,j (`weights`): w = e_i is the paper's choice, and what
/// smac_fdi_params() sets (times the group's signal gain). A group-equivalent signal (the other
/// surfaces of i's group added, weighted by effectiveness) was tried and removed: it misisolated
/// every aileron2 fault (docs/schemes/smac-fdi.md, "Experimental options").
///
/// Option per channel (not in the paper): the `coherent` detector. Eq. (17) rectifies its
/// argument, so every bit of noise in the watched command adds to Lambda; a loop whose command
/// is noisy (a stiff yaw loop: README, SMAC-FDI) lifts a healthy surface's Lambda to a stuck
/// one's. The coherent detector keeps only the argument's component at the excitation's own
/// frequency and phase (synchronous demodulation against the excitation's unit phasor,
/// Input::reference_sin/cos, each product smoothed by f_i3), and reports it on Eq. (17)'s
/// scale: Lambda = (2/pi) x its amplitude, the mean of |a sin| for a sinusoid of amplitude a
/// (a stuck surface still reads 2A/pi, Eq. 20). Noise then enters only through the f_i3 band
/// around omega. An unexcited channel's references are 0: its Lambda decays to 0.
class ActuatorHealthEvaluator {
 public:
  static constexpr int kMaxLambda = 100;  ///< steps of excitation history kept

  enum class Detector : std::uint8_t {
    rectified,  ///< Eq. (17): LP_i3(|x|) (the paper)
    coherent,   ///< (2/pi) 2 |LP_i3(x e^{-j phase})| (option)
  };

  struct Channel {
    int lambda_steps = 1;          ///< lambda, 1..kMaxLambda (found experimentally)
    model::SurfaceVector weights;  ///< w_i, one per surface; empty means e_i (the paper)
    double f3_hz = 0.0;            ///< this channel's f_i3 [Hz], >= 0; 0: Params::f3_hz
    Detector detector = Detector::rectified;
  };

  struct Params {
    double dt_s = 0.02;             ///< [s], > 0
    double f1_hz = 0.5;             ///< f_i1, Eq. (19) with epsilon 5%, Delta T ~ 1 s [Hz]
    double f3_hz = 0.5;             ///< f_i3 [Hz]
    std::vector<Channel> channels;  ///< one per surface, aircraft order
  };

  struct Input {
    model::SurfaceVector command_rad;     ///< delta_c, flight-controller commands [rad]
    model::SurfaceVector excitation_rad;  ///< delta_s(k) per surface (0 if not excited) [rad]
    /// sin and cos of each surface's excitation phase omega t at step k (0 if not excited);
    /// read only by coherent channels (may be empty when there is none).
    model::SurfaceVector reference_sin;
    model::SurfaceVector reference_cos;
  };

  struct Output {
    model::SurfaceVector lambda_rad;  ///< Lambda_i(k) [rad]
  };

  explicit ActuatorHealthEvaluator(Params params);  // validates; throws std::invalid_argument

  Output step(const Input& in);

  const Params& params() const { return params_; }
  int surface_count() const { return n_; }
  /// cbar_i, the tracked mean of each watched signal [rad].
  const model::SurfaceVector& mean_rad() const { return mean_; }
  /// True when some channel is coherent (Input::reference_sin/cos are then required).
  bool any_coherent() const { return coherent_; }
  /// Channel i's Lambda as of its last step [rad].
  double lambda_of(int i) const;

 private:
  Params params_;
  int n_ = 0;
  std::vector<numerics::LowPass> lp1_, lp3_;
  std::vector<numerics::LowPass> lp3_cos_;     ///< coherent channels: lp3_ smooths the sin product
  std::vector<model::SurfaceVector> history_;  ///< ring of delta_s, kMaxLambda + 1 deep
  int head_ = 0;                               ///< slot of delta_s(k)
  bool seeded_ = false;
  bool coherent_ = false;  ///< some channel is coherent: the references are required
  model::SurfaceVector mean_;
};

/// Names of the AHE's detectors (kind key `ahe_detector`).
inline fields::EnumNames<ActuatorHealthEvaluator::Detector> enum_names(
    ActuatorHealthEvaluator::Detector) {
  using D = ActuatorHealthEvaluator::Detector;
  static constexpr fields::EnumName<D> kNames[] = {{D::rectified, "rectified"},
                                                   {D::coherent, "coherent"}};
  return fields::names_of(kNames);
}

}  // namespace fdisim::diagnosis::smac_fdi
