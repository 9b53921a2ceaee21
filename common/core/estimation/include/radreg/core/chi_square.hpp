#pragma once
// Quantiles of the chi-square distribution, for the gate and the consistency bands.

namespace radreg::core {

// The p-quantile of chi-square with `dof` degrees of freedom by the Wilson-Hilferty cube-root
// normal approximation: within 2 % of the exact value for dof >= 3 and p <= 0.999 (dof = 3,
// p = 0.999: 16.55 against 16.27), closer as dof grows.
double chi_square_quantile(double dof, double p);

// The standard normal p-quantile (Acklam's rational approximation, relative error < 1.2e-9).
double normal_quantile(double p);

}  // namespace radreg::core
