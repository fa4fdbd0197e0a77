// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "config/scenario.h"

namespace fdisim::plot {

/// Draws the standard figures of a run directory into `<run_dir>/plots/`: flight.png (altitude,
/// airspeed, attitude, rates), surfaces.png (command against position per surface, with the
/// fault ground truth) and diagnosis_<name>.png per diagnoser (detection against the truth,
/// the isolated target against the faulty one, then the kind's own panels). Returns the files
/// written. Throws std::runtime_error when a CSV is missing or gnuplot fails.
std::vector<std::string> plot_run(const std::string& run_dir, const config::Scenario& scenario);

}  // namespace fdisim::plot
