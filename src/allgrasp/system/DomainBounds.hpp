// Finite domains for variables given none, from the constraints that are quadratic in them.
//
// A constraint a x^2 + b x + c in S (S its allowed values, a, b, c polynomials in the other
// variables) holds only where x is a real root of a x^2 + b x + (c - t) for some t in S, so
// with A, B, C the enclosures of a, b, c - S over the other variables' domains and 0 not in A,
// x lies in the hull of (-B -+ sqrt(B^2 - 4 A C)) / (2 A) (likewise x in -C / B for a
// constraint linear in x). Interval propagation over the normal form cannot see this: there
// x^2, x y, ... are separate auxiliary variables. This is how, say, the classic cyclohexane
// benchmark with one variable declared without a domain (IBEX's cyclohexan3D.bch) becomes
// searchable. Sound: only values no solution can take are removed.
#pragma once

#include <vector>

#include "allgrasp/interval/Interval.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// The system's variable domains, each unbounded one narrowed by the constraints of degree one
// or two in it whose other variables are bounded (repeated while that bounds another one).
// Bounded domains are returned as they are.
std::vector<Interval> domains_bounded_by_constraints(const PolynomialSystem& system);

}  // namespace allgrasp
