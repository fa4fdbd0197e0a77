// SPDX-License-Identifier: MIT
#pragma once

namespace fdisim::numerics {

/// Upper tail of the chi-square distribution with `dof` degrees of freedom:
/// P[X > x] = Q(dof / 2, x / 2), the regularised upper incomplete gamma function (series for
/// x < a + 1, continued fraction otherwise, as in Press et al., Numerical Recipes Sec. 6.2).
double chi_square_upper_tail(double dof, double x);

/// The x with chi_square_upper_tail(dof, x) = tail, for 0 < tail < 1 (bisection, relative
/// accuracy 1e-12): the bound an innovation test with false-alarm probability `tail` uses.
double chi_square_quantile_upper(double dof, double tail);

}  // namespace fdisim::numerics
