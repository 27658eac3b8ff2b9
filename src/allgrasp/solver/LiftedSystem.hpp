// The paper's system (17)-(19): linear rows L(x) = 0 (and linear inequalities) over the
// variables of the normal form and one new variable per distinct square (q = x^2, block Q)
// and per distinct product (b = x y, block B).
#pragma once

#include <cstddef>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {

// sum coefficient_k * x_k + constant, which must lie in `allowed` ([0,0], (-oo,0], [0,oo)).
// Coefficients are intervals: the row stands for one real row whose coefficients lie in them.
struct LinearRow {
  std::vector<std::pair<int, Interval>> terms;
  Interval constant;
  Interval allowed;
  int source = -1;  // index of the normal-form constraint, -1 for a cut
};

struct SquareDefinition {
  int square;  // q
  int base;    // x
};

struct ProductDefinition {
  int product;      // b
  int left, right;  // x, y (left < right)
};

struct LiftedSystem {
  NormalForm form;             // the normal form the rows come from
  std::size_t original_count;  // original variables first (solution width is judged on them)
  std::size_t form_count;      // variables of the normal form (original + auxiliary)
  std::size_t size;            // all variables, with the q and b ones
  std::vector<LinearRow> rows;
  std::vector<SquareDefinition> squares;
  std::vector<ProductDefinition> products;
  std::vector<std::string> names;

  // The initial box: domains of the normal form, squares and products by evaluation.
  Box initial_box() const;
  // Recomputes squares and products from their bases over the box (intersecting).
  void complete(Box& box) const;
};

LiftedSystem lift(const NormalForm& form);

}  // namespace allgrasp
