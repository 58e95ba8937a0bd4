// Chi-square quantiles for innovation gating in the attitude filter: the threshold that a
// normalised innovation squared r^T S^-1 r of a measurement with 1, 2 or 3 components stays below
// with a given probability.
#pragma once

namespace boresight {

// Cumulative distribution function of the chi-square distribution with dof degrees of freedom
// (1, 2 or 3) at x >= 0. Throws std::invalid_argument for another dof or a negative x.
double ChiSquareCdf(int dof, double x);

// The x with ChiSquareCdf(dof, x) = probability, for probability in (0, 1) and dof in {1, 2, 3};
// found by bisection to a relative accuracy of 1e-12. Throws std::invalid_argument otherwise.
double ChiSquareQuantile(int dof, double probability);

}  // namespace boresight
