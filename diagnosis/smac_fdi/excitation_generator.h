// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>
#include "fields/field.h"

namespace fdisim::diagnosis::smac_fdi {

/// SMAC-FDI excitation signals generator (Sec. 3.3): delta_s(t) = A sin(omega t), Eq. (14),
/// on the surface the isolator selects, t counted in steps from the start of that surface's
/// test (so every test starts at zero phase, without a jump).
class ExcitationGenerator {
 public:
  struct Params {
    double dt_s = 0.02;                                           ///< [s], > 0
    double amplitude_rad = 2.0 * 3.14159265358979323846 / 180.0;  ///< A (Remark 2) [rad], >= 0
    double omega_radps = 2.0 * 3.14159265358979323846;            ///< omega (Remark 2) [rad/s], > 0
    /// Option (not in the paper, which excites every surface at one omega): a surface's own
    /// omega, by surface index; an entry 0 or a surface past the end takes `omega_radps`
    /// [rad/s], each >= 0. Empty (default): every surface at `omega_radps`.
    std::vector<double> surface_omega_radps;
    /// Option (not in the paper; the `robust` preset): the amplitude follows the dynamic
    /// pressure, A (V_ref / V)^2 clamped to [A, max_amplitude_scale A], so that the moment of
    /// the excitation, and with it the response the isolator measures, is that of A at V_ref
    /// (Sec. 3.3: "as large as possible" against disturbances, small enough for the mission).
    /// 0 (default): A at every airspeed [m/s], >= 0.
    double qbar_reference_mps = 0.0;
    double max_amplitude_scale = 1.5;  ///< [-], >= 1
  };

  struct Input {
    int surface = -1;           ///< surface to excite, -1 none
    double airspeed_mps = 0.0;  ///< V for qbar_reference_mps (ignored when that is 0) [m/s]
  };

  struct Output {
    int surface = -1;             ///< surface excited, -1 none
    double excitation_rad = 0.0;  ///< delta_s to add to that surface's command [rad]
    double phase_rad = 0.0;       ///< omega t of delta_s [rad] (the coherent AHE's reference)
    double amplitude_rad = 0.0;   ///< the amplitude of delta_s this step [rad]
  };

  explicit ExcitationGenerator(const Params& params);  // validates

  Output step(const Input& in);

  const Params& params() const { return params_; }
  /// The omega surface `surface` is excited at [rad/s].
  double omega_of(int surface) const;
  /// Steps since the current surface's excitation began.
  std::int64_t steps_into_test() const { return n_; }

 private:
  Params params_;
  int surface_ = -1;
  std::int64_t n_ = 0;
};

template <class V>
void visit_fields(V& v, ExcitationGenerator::Params& p) {
  constexpr double kPi = 3.14159265358979323846;
  v.field(fields::Field{"excitation_amplitude_deg", "deg", "A of delta_s (Remark 2)",
                        fields::at_least(0)}
              .scaled(kPi / 180.0),
          p.amplitude_rad);
  v.field(fields::Field{"excitation_frequency_hz", "Hz", "omega / 2 pi of delta_s (Remark 2)",
                        fields::positive()}
              .scaled(2.0 * kPi),
          p.omega_radps);
  v.field({"excitation_qbar_reference_mps", "m/s",
           "A follows the dynamic pressure: A (V_ref / V)^2, clamped; 0: A at every airspeed",
           fields::at_least(0)},
          p.qbar_reference_mps);
  v.field({"excitation_max_scale", "", "largest factor on A of excitation_qbar_reference_mps",
           fields::at_least(1)},
          p.max_amplitude_scale);
}

}  // namespace fdisim::diagnosis::smac_fdi
