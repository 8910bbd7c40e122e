// wheelset/kalker.hpp — Kalker's creepage coefficient c11 (paper §3.3, ref. [8]).
//
// Kalker's thesis Table E.3 (as coded in CONTACT's `linrol`), docs/sources.md §3.1:
// rows g = 0.1 … 1.0 for a < b (g = a/b) and for a > b (g = b/a), columns
// ν = 0, 0.25, 0.5. Interpolation as CONTACT: linear in g between rows and
// quadratic (Lagrange) in ν on 1/c11. Exact at the table nodes.
#pragma once

namespace labrador {

// c11 for the semi-axis ratio a/b ∈ [0.1, 10] and Poisson's ratio ν ∈ [0, 0.5].
// Throws std::domain_error outside those ranges.
double kalker_c11(double a_over_b, double poisson_ratio);

}  // namespace labrador
