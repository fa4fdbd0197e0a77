// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "app/campaign/campaign_criteria.h"

// The envelope as heat maps: one PNG per diagnoser and criterion, a tile per cell, green where
// it passes, red where it fails, grey without data, each tile labelled with its figure.
namespace fdisim::campaign {

/// Writes out_dir/envelope-<diagnoser>-<criterion>[-<class>].png (and the .gp and .dat it is
/// drawn from) for campaigns cut along one or two axes; returns the PNG file names (none for
/// more than two axes or no criteria). Throws std::runtime_error when gnuplot fails.
std::vector<std::string> write_heat_maps(const Judgement& judgement, const Judged& judged,
                                         const std::string& out_dir);

/// A verdict's figure in a few characters (a tile's label): 93%, 0.8 /h, 1.25 s, never.
std::string short_figure(const Verdict& v);

}  // namespace fdisim::campaign
