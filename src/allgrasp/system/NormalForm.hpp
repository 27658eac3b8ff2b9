// The paper's normal form (section V): every constraint a linear combination of constants,
// x_i, x_i^2 and x_i x_j. Terms of higher degree are rewritten with auxiliary variables, each
// defined by an equation of that same form (aux - u v = 0), so any polynomial system can be
// brought to it.
#pragma once

#include <cstddef>
#include <vector>

#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

struct AuxiliaryDefinition {
  int variable;       // the auxiliary variable
  Monomial monomial;  // the product of original variables it stands for
};

struct NormalForm {
  PolynomialSystem system;  // the original variables first, then the auxiliary ones
  std::vector<AuxiliaryDefinition> auxiliaries;

  // Completes a point of the original variables with the auxiliary values it implies.
  std::vector<double> lift(const std::vector<double>& original_point) const;
  // The same for a box (auxiliary intervals by evaluation of their monomials).
  Box lift(const Box& original_box) const;
};

struct NormalFormOptions {
  std::size_t max_auxiliaries = 1'000'000;
};

// Throws InputError when more than options.max_auxiliaries variables would be needed.
NormalForm to_normal_form(const PolynomialSystem& system, const NormalFormOptions& options = {});

}  // namespace allgrasp
