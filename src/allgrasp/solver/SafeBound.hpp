// Rigorous bounds from an approximate LP solution (Neumaier and Shcherbina, "Safe bounds in
// linear and mixed-integer linear programming", Math. Programming 99, 2004).
//
// For rows sum_j a_ij x_j + c_i in allowed_i over the box X and any multipliers y,
//   c^T x = y^T (A x) + (c - A^T y)^T x  >=  sum_i y_i * (A x)_i bound  +  lower((c - A^T y) . X)
// evaluated in interval arithmetic with the interval rows, whatever the LP solver's rounding.
// The multipliers only need to be good, not exact: the bound is valid for any y.
#pragma once

#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"

namespace allgrasp {

// Lower bound of objective . x over { x in box : every row holds }. The objective is dense
// over the box's variables. -oo when the multipliers give nothing finite.
double safe_lower_bound(const std::vector<LinearRow>& rows, const std::vector<double>& objective,
                        const std::vector<double>& multipliers, const Box& box);

// True when the multipliers prove that no x in the box satisfies every row (a Farkas
// certificate checked in interval arithmetic: the bound of the zero objective exceeds 0).
bool proves_infeasible(const std::vector<LinearRow>& rows, const std::vector<double>& multipliers,
                       const Box& box);

}  // namespace allgrasp
