// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

#include "diagnosis/sfdi/decision.h"

namespace fdisim::diagnosis::sfdi {

/// Plain-text weights file (no YAML dependency in diagnosis/):
///   # comment lines
///   sfdi-weights 1
///   V 1.234e+00
///   alpha ...            one line per channel, names and order of SFDI Eq. (5)
/// Values are written with 17 significant digits, so a write/read round trip is exact.
void write_weights(std::ostream& out, const SfdiWeights& w, const std::string& comment = "");
/// Throws std::runtime_error naming the line on a bad header, name, order, value or count.
SfdiWeights read_weights(std::istream& in);

void write_weights_file(const std::string& path, const SfdiWeights& w,
                        const std::string& comment = "");
SfdiWeights read_weights_file(const std::string& path);

}  // namespace fdisim::diagnosis::sfdi
