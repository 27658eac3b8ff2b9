// Variables that an equation defines from the others, v = p(w), as in systems that name their
// monomials (IBEX's Fourbar-icse.bch: SE(7) = X1*Y1, SE(8) = Y1*SE(3), ...). Solution boxes are
// judged on the original variables, the search splits them and the LPs bound them: a defined
// variable counted among them would have to be split and narrowed to sigma too, although
// propagation through its definition bounds it from the others. Marked kDefined, it is still
// reported with each solution.
#pragma once

#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// The system with its defined variables marked kDefined and placed after the original ones
// (then the auxiliary ones, in their order); constraints and angles renumbered. An original
// variable v is defined by an equation c v + q(w) = 0 when c is a nonzero point coefficient, v
// occurs in no other term of it, q is of degree 2 or more (a linear equation defines nothing:
// the LPs handle it exactly), v is no angle's cosine or sine, and the definitions stay acyclic
// (so the variables left original determine every defined one). Each equation defines at most
// one variable: of several candidates, the one declared last. The solution set is unchanged.
PolynomialSystem with_defined_variables(const PolynomialSystem& system);

}  // namespace allgrasp
