// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "model/aircraft_model.h"
#include "model/wind_model.h"
#include "plant/actuator.h"
#include "plant/surface_fault.h"

namespace fdisim::plant {

/// The plant block: actuators with faults, then the rigid body integrated with fixed-step RK4.
///
/// Faults (plant/surface_fault.h; at most one per surface at any step): a fault active at
/// step k governs the surface over [t_{k-1}, t_k] and its aerodynamic effectiveness over that
/// step. Rupp Eq. 4.1, u_f = u + sigma_A (u_bar - u): stuck (u_bar = angle), lock_in_place
/// (u_bar = the position at t_{start-1}, the last one reached under command), oscillating
/// (u_bar(t) square or sine, t = (k - start_step) dt from integers) force the position; a
/// hard_over surface moves one rate-limited step toward its limit per base step; a floating
/// surface gets effectiveness 0 and trails toward 0 (streamlined) through the actuator's lag
/// and rate limit; loss_of_effectiveness keeps the commanded motion with effectiveness factor.
///
/// Step contract: output k is the state at t_k = k * dt. step(k, in) takes the commands of
/// step k-1 (the plant's input is the loop's one delayed edge), advances the actuators by one
/// base step, and integrates the rigid body from t_{k-1} to t_k in `substeps` RK4 substeps
/// with each surface moving linearly from its position at t_{k-1} to its position at t_k.
///
/// Wind (optional, model/wind_model.h): the wind sample of step k is the WindModel stepped
/// to k from the state at t_{k-1} (altitude, airspeed, attitude); it is held over
/// [t_{k-1}, t_k] and also gives the air data of output k. Step 0's sample comes from the
/// initial state. Its translational wind enters through v_air = v_B - R_BN wind_N (airspeed,
/// alpha, beta; SFDI Eq. 1), its rates p_g, q_g, r_g through the damping terms
/// (omega - omega_g). Without wind no WindModel exists and nothing is drawn.
class AircraftPlant {
 public:
  struct Params {
    model::AircraftParams aircraft;
    std::int64_t dt_ns = 5'000'000;  ///< base step [ns]
    int substeps = 1;                ///< RK4 substeps per base step, >= 1
    model::RigidBodyState initial_state;
    model::SurfaceVector initial_deflection_rad;  ///< size = number of surfaces
    double initial_throttle = 0.0;
    std::vector<SurfaceFault> faults;  ///< windows on one surface must not overlap
    /// Wind model (constant, Dryden, gusts); nullopt: still air. Its dt_ns must equal dt_ns.
    std::optional<model::WindParams> wind;
  };

  struct Input {
    model::SurfaceVector command_rad;  ///< one per surface [rad]
    double throttle_cmd = 0.0;         ///< [0, 1]
  };

  struct Output {
    std::int64_t step = 0;
    model::RigidBodyState state;
    model::SurfaceVector deflection_rad;  ///< actual surface positions at t_k [rad]
    double throttle = 0.0;                ///< actual throttle at t_k [-]
    model::AirData air;
    Eigen::Vector3d specific_force_B_mps2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw
    // Ground truth of the faults at step k (the fault that governed [t_{k-1}, t_k]).
    std::uint32_t stuck_mask = 0;  ///< bit i set: some fault (any kind) on surface i
    std::array<SurfaceFaultKind, model::kMaxSurfaces>
        fault_kind{};                    ///< per surface; none if healthy
    model::SurfaceVector effectiveness;  ///< aerodynamic multiplier per surface [-], 1 healthy
    model::WindSample wind;  ///< the wind held over [t_{k-1}, t_k] (zero without a wind model)
  };

  explicit AircraftPlant(Params params);  // validates; throws std::invalid_argument

  /// Output at step 0 (the initial condition), without advancing.
  const Output& initial_output() const { return out_; }
  /// Advances from step k-1 to step k. Requires k == last step + 1.
  const Output& step(std::int64_t k, const Input& in);

  const Params& params() const { return params_; }
  const model::AircraftModel& model() const { return model_; }

 private:
  Params params_;
  model::AircraftModel model_;
  std::unique_ptr<model::WindModel> wind_;
  std::vector<Actuator> actuators_;
  double throttle_lag_gain_;
  double dt_s_;
  Output out_;
};

/// Classic fixed-step RK4 of x' = f(x) over one step h on the rigid body state; the
/// quaternion is renormalised after the step. `f(state, tau)` gets tau in [0, 1] across the step.
template <class F>
model::RigidBodyState rk4_step(const model::RigidBodyState& x, double h_s, F&& f);

}  // namespace fdisim::plant

#include "plant/rk4.inl"
