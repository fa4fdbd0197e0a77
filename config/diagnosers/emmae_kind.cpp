// SPDX-License-Identifier: MIT
// Kind `emmae`: Rupp ch. 4, the bank whose failure hypotheses are EKFs estimating the stuck
// position or the failed sensor's output (diagnosis/mmae, README section "MMAE and EMMAE").
#include "config/diagnosers/mmae_kind.h"
#include "config/diagnosers/mmae_setup.h"
#include "diagnosis/mmae/mmae_diagnoser.h"

namespace fdisim::config {

DiagnoserKind emmae_kind() {
  DiagnoserKind kind;
  kind.kind = "emmae";
  kind.description = "EMMAE: EKF bank, lock-in-place position and sensor output (Rupp ch. 4)";
  kind.make = [](MapReader& params,
                 const DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
    const mmae_setup::Selection sel = mmae_setup::read_selection(params, context);
    diagnosis::Emmae::Params p;
    p.sigma10 = params.optional<double>("sigma10", p.sigma10, positive());
    p.sigma30 = params.optional<double>("sigma30", p.sigma30, positive());
    mmae_setup::read_shared_params(params, p);
    // Rupp Eq. 4.60-4.61: Q_p per filter; one value for the actuators, one for the sensors.
    const double qp_actuators = params.optional<double>("qp_actuators", 0.001, non_negative());
    const double qp_sensors = params.optional<double>("qp_sensors", 0.001, non_negative());
    // The jump rule (ours, off by default; diagnosis/mmae/failure_ekf.h): Q_p inflated by
    // jump_qp for one step when a filter's NIS over jump_window_steps passes the chi-square
    // bound of upper tail jump_tail.
    p.jump_window_steps = params.optional<int>("jump_window_steps", 0, at_least(0));
    p.jump_tail = params.optional<double>("jump_tail", p.jump_tail, Bounds{0.0, 1.0, true, true});
    p.jump_qp = params.optional<double>("jump_qp", p.jump_qp, positive());
    params.finish();
    if (!context.trim) return nullptr;
    mmae_setup::Bank bank = mmae_setup::build_bank(sel, context);
    p.model = bank.model;
    p.normalization = bank.normalization;
    if (sel.rr_from_sensors) p.rr_diag = mmae_setup::sensor_noise_rr(bank, context);
    for (int i : bank.actuator_inputs) p.actuators.push_back({i, qp_actuators});
    for (int i : bank.sensor_outputs) p.sensors.push_back({i, qp_sensors});
    p.ts_s = static_cast<double>(context.dt_ns()) * 1e-9;
    p.declaration = sel.declaration;
    return std::make_unique<diagnosis::EmmaeDiagnoser>(std::move(p), std::move(bank.map),
                                                       std::move(bank.targets));
  };
  kind.plots = mmae_setup::probability_plots();
  for (const DiagnoserPlot& p : mmae_setup::parameter_plots()) kind.plots.push_back(p);
  return kind;
}

}  // namespace fdisim::config
