// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/smac_fdi_diagnoser.h"

#include <stdexcept>
#include <utility>

namespace fdisim::diagnosis::smac_fdi {

SmacFdiDiagnoser::SmacFdiDiagnoser(SmacFdi::Params params, model::SurfaceVector initial_command_rad)
    : fdi_(std::move(params)), initial_command_rad_(std::move(initial_command_rad)) {
  if (initial_command_rad_.size() != fdi_.surface_count()) {
    throw std::invalid_argument(
        "SmacFdiDiagnoser.initial_command_rad: expected one entry per aircraft surface");
  }
  DiagnoserNames n = names(fdi_.params());
  targets_ = std::move(n.targets);
  signals_ = std::move(n.signals);
}

DiagnoserNames SmacFdiDiagnoser::names(const SmacFdi::Params& params) {
  DiagnoserNames n;
  // The verdict's own columns (fault_detected, isolated, under_test) are recorded by the
  // framework; the signals are what the paper's Figs. 7-10 draw besides them.
  n.signals = {"isolator_mode",          "gamma1_radps",         "gamma2_radps",
               "gamma2_threshold_radps", "residual_p_radps",     "residual_q_radps",
               "residual_r_radps",       "lp1_residual_p_radps", "lp1_residual_q_radps",
               "lp1_residual_r_radps",   "excitation_rad"};
  const auto& surfaces = params.residual.model.aircraft.surfaces;
  for (const auto& s : surfaces) {
    n.targets.push_back(s.name);
    n.signals.push_back("lambda_" + s.name + "_rad");
  }
  for (const auto& s : surfaces) n.signals.push_back("lambda_threshold_" + s.name + "_rad");
  if (params.use_lock_in) {
    // Lock-in health evaluation (option): estimate of the tested surface's missing fraction,
    // its standard deviation, the blocks in it, the verdict (0 undecided, 1 healthy, 2 failed).
    for (const char* name : {"lockin_missing_fraction", "lockin_sigma", "lockin_blocks",
                             "lockin_verdict", "lockin_failed_fraction"}) {
      n.signals.emplace_back(name);
    }
  }
  if (params.use_response) {
    // Rate-response test (option): rho of the test window, its standard error, rho of the
    // recovery window, and the boundary they are judged against.
    for (const char* name :
         {"response_rho", "response_se", "response_recovery_rho", "response_boundary"}) {
      n.signals.emplace_back(name);
    }
  }
  n.signals.push_back("valid");
  return n;
}

void SmacFdiDiagnoser::step(const Observation& in, Verdict& out) {
  SmacFdi::Input d;
  d.gyro_B_radps = in.gyro_B_radps;
  d.air = {in.airspeed_mps, in.alpha_rad, in.beta_rad};
  d.accel_B_mps2 = in.accel_B_mps2;
  d.euler_rad = in.euler_rad;
  d.command_rad = in.has_commands ? in.command_rad : initial_command_rad_;
  const SmacFdi::Output o = fdi_.step(d);

  out.fault_detected = o.fault_detected;
  out.isolated = o.isolated_surface;
  out.under_test = o.surface_under_test;
  out.excite_surface = o.surface_under_test;
  out.excitation_rad = o.excitation_value_rad;

  const int n = fdi_.surface_count();
  std::size_t i = 0;
  out.signals[i++] = static_cast<double>(static_cast<int>(o.mode));
  out.signals[i++] = o.gamma1_radps;
  out.signals[i++] = o.gamma2_radps;
  out.signals[i++] = fdi_.detector().threshold_radps();
  for (int a = 0; a < 3; ++a) out.signals[i++] = o.residual_radps[a];
  for (int a = 0; a < 3; ++a) out.signals[i++] = o.lp1_residual_radps[a];
  out.signals[i++] = o.excitation_value_rad;
  for (int s = 0; s < n; ++s) out.signals[i++] = o.lambda_rad[s];
  for (int s = 0; s < n; ++s) {
    out.signals[i++] =
        fdi_.params().isolator.surfaces[static_cast<std::size_t>(s)].lambda_threshold_rad;
  }
  if (fdi_.params().use_lock_in) {
    out.signals[i++] = o.lock_in.missing_fraction;
    out.signals[i++] = o.lock_in.sigma;
    out.signals[i++] = static_cast<double>(o.lock_in.blocks);
    out.signals[i++] = static_cast<double>(static_cast<int>(o.lock_in.verdict));
    out.signals[i++] = fdi_.params().lock_in.failed_fraction;
  }
  if (fdi_.params().use_response) {
    out.signals[i++] = o.response.test.rho;
    out.signals[i++] = o.response.test.se;
    out.signals[i++] = o.response.recovery.rho;
    out.signals[i++] = fdi_.params().isolator.response_boundary;
  }
  out.signals[i++] = o.valid ? 1.0 : 0.0;
}

}  // namespace fdisim::diagnosis::smac_fdi
