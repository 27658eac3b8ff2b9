// Helpers shared by the solver tests: random polynomial systems built around a planted
// solution, the lifted image of a point (normal form, then squares and products), boxes around
// it, and checks that a result keeps the planted point.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/interval/Interval.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "allgrasp/system/Polynomial.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"
#include "support/random.hpp"

namespace allgrasp::test {

// A random monomial of exactly `degree` over variables [0, variables).
inline Polynomial random_monomial(Rng& rng, int variables, int degree) {
  Polynomial m(Interval(1.0));
  for (int k = 0; k < degree; ++k) m *= Polynomial::variable(uniform_int(rng, 0, variables - 1));
  return m;
}

// An integer-ish coefficient: mostly a small integer, sometimes a quarter or a decimal such as
// 0.3 enclosed as the interval of its two neighbouring doubles (as read from a file).
inline Interval random_coefficient(Rng& rng) {
  const int kind = uniform_int(rng, 0, 5);
  int k = 0;
  while (k == 0) k = uniform_int(rng, -5, 5);
  if (kind == 0) return Interval(k / 4.0);
  if (kind == 1) {
    const double c = k / 10.0;
    return Interval(std::nextafter(c, -HUGE_VAL), std::nextafter(c, HUGE_VAL));
  }
  return Interval(static_cast<double>(k));
}

// g(x) with every variable in a linear term (so that a square system is generically regular)
// and `extra` monomials of degrees 2..degree, at least one of degree `degree`.
inline Polynomial random_polynomial(Rng& rng, int variables, int degree, int extra) {
  Polynomial g;
  for (int i = 0; i < variables; ++i)
    if (uniform_int(rng, 0, 3) != 0)
      g += Polynomial(random_coefficient(rng)) * Polynomial::variable(i);
  for (int k = 0; k < extra; ++k) {
    const int d = k == 0 ? degree : uniform_int(rng, 2, degree);
    g += Polynomial(random_coefficient(rng)) * random_monomial(rng, variables, d);
  }
  return g;
}

// A system that the planted point solves: each constraint is g(x) - g(p) (relation) 0 with g(p)
// an interval enclosure, so p is an exact solution of one of the systems the interval
// coefficients stand for. Domains [-half_width, half_width].
struct Planted {
  PolynomialSystem system;
  std::vector<double> point;
};

struct PlantedOptions {
  int variables = 2;
  int equations = 2;
  int degree = 2;
  double half_width = 2.0;
  // Points k / 64: their squares and products of up to 4 factors are exact doubles, so that the
  // lifted point (auxiliaries, squares, products) is the exact image of p.
  bool dyadic = false;
  int inequalities = 0;  // added g(x) - g(p) <= 0 or >= 0 (active at p) or with slack
};

inline Planted planted_system(Rng& rng, const PlantedOptions& o) {
  Planted planted;
  for (int i = 0; i < o.variables; ++i) {
    planted.system.add_variable(
        {"x" + std::to_string(i), Interval(-o.half_width, o.half_width), VariableRole::kOriginal});
    double p = uniform(rng, -0.75 * o.half_width, 0.75 * o.half_width);
    if (o.dyadic) p = std::round(p * 64.0) / 64.0;
    planted.point.push_back(p);
  }
  auto add = [&](Relation relation, double slack) {
    const Polynomial g = random_polynomial(rng, o.variables, o.degree, uniform_int(rng, 1, 3));
    const Interval at_p = g.evaluate(planted.point);
    Polynomial f = g - Polynomial(at_p);
    if (slack != 0) f += Polynomial(Interval(relation == Relation::kLessEqual ? -slack : slack));
    planted.system.add_constraint({std::move(f), relation, 0});
  };
  for (int k = 0; k < o.equations; ++k) add(Relation::kEqual, 0.0);
  for (int k = 0; k < o.inequalities; ++k)
    add(uniform_int(rng, 0, 1) ? Relation::kLessEqual : Relation::kGreaterEqual,
        uniform_int(rng, 0, 1) ? 0.0 : 0.5);
  return planted;
}

// The image of an original point in the lifted variables: the normal form's auxiliaries, then
// q = x^2 and b = x y (exact when the point is dyadic).
inline std::vector<double> lifted_point(const LiftedSystem& lifted,
                                        const std::vector<double>& original) {
  std::vector<double> point = lifted.form.lift(original);
  point.resize(lifted.size, 0.0);
  for (const auto& s : lifted.squares) point[s.square] = point[s.base] * point[s.base];
  for (const auto& p : lifted.products) point[p.product] = point[p.left] * point[p.right];
  return point;
}

// The lifted box over an original box: auxiliaries by evaluation, then squares and products.
inline Box lifted_box(const LiftedSystem& lifted, const Box& original) {
  const Box form = lifted.form.lift(original);
  Box box(lifted.size);
  for (std::size_t i = 0; i < lifted.form_count; ++i) box[i] = form[i];
  lifted.complete(box);
  return box;
}

// A random box inside `domain` that holds `point`: each side at a random distance of up to a
// random width (from 1e-9 to the whole domain), sometimes zero (the point on a face).
inline Box random_box_around(Rng& rng, const std::vector<double>& point, const Box& domain) {
  Box box(point.size());
  for (std::size_t i = 0; i < point.size(); ++i) {
    const double width = domain[i].width() * std::pow(10.0, uniform(rng, -9.0, 0.0));
    const double below = uniform_int(rng, 0, 4) == 0 ? 0.0 : uniform(rng, 0.0, width);
    const double above = uniform_int(rng, 0, 4) == 0 ? 0.0 : uniform(rng, 0.0, width);
    box[i] = intersect(Interval(point[i] - below, point[i] + above), domain[i]);
    if (!box[i].contains(point[i])) box[i] = Interval(point[i]);
  }
  return box;
}

// The first `count` intervals of a box.
inline Box head(const Box& box, std::size_t count) {
  return Box(std::vector<Interval>(box.begin(), box.begin() + static_cast<long>(count)));
}

inline bool head_contains(const Box& box, const std::vector<double>& point) {
  if (box.is_empty() || box.size() < point.size()) return false;
  for (std::size_t i = 0; i < point.size(); ++i)
    if (!box[i].contains(point[i])) return false;
  return true;
}

inline std::string describe_point(const std::vector<double>& point) {
  std::ostringstream out;
  out.precision(17);
  out << "(";
  for (std::size_t i = 0; i < point.size(); ++i) out << (i ? ", " : "") << point[i];
  out << ")";
  return out.str();
}

inline std::string describe_system(const PolynomialSystem& system) {
  std::ostringstream out;
  auto name = [&](int i) { return system.name_of(i); };
  for (const auto& v : system.variables()) out << "  " << v.name << " in " << v.domain << "\n";
  for (const auto& c : system.constraints())
    out << "  " << c.polynomial.to_string(name) << " " << to_string(c.relation) << " 0\n";
  return out.str();
}

// Solves a polynomial system through the whole pipeline.
inline SolveResult solve_system(const PolynomialSystem& system, const SolverOptions& options) {
  const LiftedSystem lifted = lift(to_normal_form(system));
  return solve(lifted, options);
}

// Does some solution box (or, when `open` is set, some open box) hold the point in its
// original variables?
inline bool result_contains(const SolveResult& result, const std::vector<double>& point,
                            bool open = false) {
  for (const auto& s : result.solutions)
    if (head_contains(s.box, point)) return true;
  if (open)
    for (const auto& b : result.open_boxes)
      if (head_contains(b, point)) return true;
  return false;
}

// The variables of [0, count) that are not among `parameters`, in order.
inline std::vector<int> dependent_variables(int count, const std::vector<int>& parameters) {
  std::vector<int> dependent;
  for (int j = 0; j < count; ++j)
    if (std::find(parameters.begin(), parameters.end(), j) == parameters.end())
      dependent.push_back(j);
  return dependent;
}

// Newton's method on the equations of `system` in the `dependent` variables (as many as there
// are equations), the others held at their values in `x`: the point once a step is below
// `tolerance`, nothing when it does not converge in `iterations`.
inline std::optional<std::vector<double>> solve_for_dependent(const PolynomialSystem& system,
                                                              std::vector<double> x,
                                                              const std::vector<int>& dependent,
                                                              int iterations, double tolerance) {
  std::vector<const Polynomial*> equations;
  for (const auto& c : system.constraints())
    if (c.relation == Relation::kEqual) equations.push_back(&c.polynomial);
  const auto m = static_cast<long>(equations.size());
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd J(m, m);
    Eigen::VectorXd f(m);
    for (long i = 0; i < m; ++i) {
      f[i] = equations[i]->evaluate(x).mid();
      for (long a = 0; a < m; ++a)
        J(i, a) = derivative(*equations[i], dependent[a]).evaluate(x).mid();
    }
    const Eigen::VectorXd step = J.fullPivLu().solve(f);
    if (!step.allFinite()) return std::nullopt;
    for (long a = 0; a < m; ++a) x[dependent[a]] -= step[a];
    if (step.lpNorm<Eigen::Infinity>() < tolerance) return x;
  }
  return std::nullopt;
}

}  // namespace allgrasp::test
