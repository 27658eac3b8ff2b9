// Reads the polynomial subset of Minibex (design.md section 4) into a PolynomialSystem.
//
// Supported: sections Constants, Variables, Constraints and end (keywords in either case);
// constants `name = expr;` or `name in expr;` or `name in [a, b];`; variables with domains,
// vectors `x[3]` and arrays `x[2][3]` (components x[i] from 0 or x(i) from 1); constraints
// `lhs = rhs`, `<=`, `>=` over + - * / ^ with integer exponents, parentheses, sqr(e), pi and
// interval constants [a, b]. Angles: cos(t) and sin(t) of a variable t are replaced by new
// variables c, s with c^2 + s^2 = 1 and t's domain turned into the exact arc; cos and sin of a
// constant are constants. A power of a nonlinear sum over several bounded variables gets an
// auxiliary variable for the sum where the constraint is a sum of such even powers of one sign
// (MinibexOptions::name_powered_sums). Anything else (sin of an expression, exp,
// loops, functions) is refused with an InputError naming the file, the line and the construct.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

struct MinibexOptions {
  // Refuse an expression whose expansion exceeds this many terms.
  std::size_t max_terms = 1'000'000;
  // Refuse exponents above this.
  int max_exponent = 10'000;
  // Write a power of a sum of degree 2 or more over several bounded variables, (a + b x y +
  // c z)^n, as u^n with an auxiliary variable u and the equation u = a + b x y + c z, instead of
  // expanding it, where the constraint is a sum of such even powers with coefficients of one
  // sign (elsewhere, and for linear or one-variable sums, it is expanded).
  bool name_powered_sums = true;
  // Mark the variables that an equation defines from the others (v = p(w), p of degree 2 or
  // more) as kDefined, after the original ones (with_defined_variables): the search then judges,
  // splits and bounds by LP only the others.
  bool defined_variables = true;
};

PolynomialSystem read_minibex(std::string_view text, const std::string& file = "<input>",
                              const MinibexOptions& options = {});
PolynomialSystem read_minibex_file(const std::string& path, const MinibexOptions& options = {});

// The number of real solutions a file states in a comment "// expected-solutions: N" (the
// benchmark systems' convention), if it states one.
std::optional<int> expected_solutions_in_file(const std::string& path);

}  // namespace allgrasp
