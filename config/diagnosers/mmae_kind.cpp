// SPDX-License-Identifier: MIT
// Kind `mmae`: Rupp ch. 3, the bank of Kalman filters with Bayesian hypothesis testing
// (diagnosis/mmae, README section "MMAE and EMMAE").
#include "config/diagnosers/mmae_kind.h"

#include "config/diagnosers/mmae_setup.h"
#include "diagnosis/mmae/mmae_diagnoser.h"

namespace fdisim::config {

DiagnoserKind mmae_kind() {
  DiagnoserKind kind;
  kind.kind = "mmae";
  kind.description = "MMAE: Kalman filter bank, hard actuator/sensor failures (Rupp ch. 3)";
  kind.make = [](MapReader& params,
                 const DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
    mmae_setup::BankKindParams<diagnosis::Mmae::Params> k;
    read_fields(params, k);
    params.finish();
    mmae_setup::check_selection(params, context, k.selection);
    const mmae_setup::Selection& sel = k.selection;
    diagnosis::Mmae::Params p = k.bank;
    if (!context.trim) return nullptr;
    mmae_setup::Bank bank = mmae_setup::build_bank(sel, context);
    p.model = bank.model;
    p.normalization = bank.normalization;
    if (sel.matched.rr_from_sensors) p.rr_diag = mmae_setup::sensor_noise_rr(bank, context);
    p.monitored_actuators = bank.actuator_inputs;
    p.monitored_sensors = bank.sensor_outputs;
    p.ts_s = static_cast<double>(context.dt_ns()) * 1e-9;
    return std::make_unique<diagnosis::MmaeDiagnoser>(std::move(p), std::move(bank.map),
                                                      std::move(bank.targets));
  };
  kind.plots = mmae_setup::probability_plots();
  kind.params = table_params(mmae_setup::BankKindParams<diagnosis::Mmae::Params>{});
  return kind;
}

}  // namespace fdisim::config
