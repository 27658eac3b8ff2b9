// Planted stress (docs/reliability.md, issue #28): random polynomial systems with a planted
// real solution, solved by the complete search and checked for the three promises of
// design.md section 3: every planted solution lies in a returned box (or an open box when the
// search stopped), every certified box holds a root (floating-point Newton from its midpoint
// converges inside it), no root is certified twice. Then random planted grasps
// of the paper's fingers and of general fingers (stress_grasps.cpp). Prints the counts; exit
// status 1 when anything was lost or wrong.
//
//   stress [--systems N] [--grasps M] [--general-grasps G] [--seed S] [--max-variables V]
//          [--time-limit T] [--long] [--verbose]
//
// --long: 10 000 systems of 2 to 12 variables, 1 000 grasps of each kind (hours); the default
// is the CI-sized run of `make test` (seconds).
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/GuardedSimplex.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"
#include "stress_grasps.hpp"

using namespace allgrasp;

namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// What makes a system hard, drawn per system.
struct Kind {
  bool badly_scaled = false;   // variables over 1e-3 .. 1e3, coefficients over many decades
  bool near_boundary = false;  // some planted coordinates on or next to a domain bound
  bool near_singular = false;  // the last equation nearly the first: a small Jacobian minor
};

struct PlantedSystem {
  PolynomialSystem system;
  std::vector<double> point;
  std::vector<double> scale;  // half the width of each variable's domain
  Kind kind;
  int degree = 0;
};

// A monomial of `degree` factors over variables [0, n).
Monomial random_monomial(Rng& rng, int n, int degree) {
  Monomial m;
  for (int k = 0; k < degree; ++k) m = m * Monomial::variable(uniform_int(rng, 0, n - 1));
  return m;
}

// g with a linear term in most variables (so that the square system is generically regular)
// and a few monomials of degree 2..degree, each coefficient divided by the monomial's size over
// the domain and multiplied by a random power of ten when badly scaled: the terms then differ
// by orders of magnitude, as in a model whose units were chosen independently.
Polynomial random_polynomial(Rng& rng, const PlantedSystem& p, int degree) {
  const int n = static_cast<int>(p.point.size());
  auto coefficient = [&](const Monomial& m) {
    double size = 1;
    for (const auto& [v, e] : m.factors()) size *= std::pow(p.scale[v], e);
    int k = 0;
    while (k == 0) k = uniform_int(rng, -9, 9);
    double c = k / size;
    if (p.kind.badly_scaled) c *= std::pow(10.0, uniform_int(rng, -4, 4));
    return Interval(c);
  };
  Polynomial g;
  for (int i = 0; i < n; ++i)
    if (uniform_int(rng, 0, 3) != 0) {
      const Monomial m = Monomial::variable(i);
      g.add_term(coefficient(m), m);
    }
  const int extra = uniform_int(rng, 1, 3);
  for (int k = 0; k < extra; ++k) {
    const Monomial m = random_monomial(rng, n, k == 0 ? degree : uniform_int(rng, 2, degree));
    g.add_term(coefficient(m), m);
  }
  return g;
}

PlantedSystem planted_system(Rng& rng, int max_variables) {
  PlantedSystem p;
  // Mostly small systems, a few up to max_variables (the search grows fast with n).
  const double u = uniform(rng, 0, 1);
  const int n = 2 + static_cast<int>(std::floor(u * u * u * (max_variables - 1)));
  p.degree = uniform_int(rng, 2, 4);
  p.kind.badly_scaled = uniform_int(rng, 0, 2) == 0;
  p.kind.near_boundary = uniform_int(rng, 0, 2) == 0;
  p.kind.near_singular = uniform_int(rng, 0, 3) == 0;
  for (int i = 0; i < n; ++i) {
    const double s = p.kind.badly_scaled ? std::pow(10.0, uniform(rng, -3, 3)) : 1.0;
    const double centre = s * uniform(rng, -0.5, 0.5);
    const Interval domain(centre - s, centre + s);
    double x = centre + s * uniform(rng, -0.8, 0.8);
    if (p.kind.near_boundary && uniform_int(rng, 0, 1) == 0) {
      // On the bound (a joint at its limit), or a few units in the last place inside.
      const double bound = uniform_int(rng, 0, 1) ? domain.lo() : domain.hi();
      const int ulps = uniform_int(rng, 0, 1) ? 0 : uniform_int(rng, 1, 1000);
      x = bound;
      for (int k = 0; k < ulps; ++k) x = std::nextafter(x, centre);
    }
    p.system.add_variable({"x" + std::to_string(i), domain, VariableRole::kOriginal});
    p.point.push_back(x);
    p.scale.push_back(s);
  }
  // f = g - g(p), g(p) enclosed: p solves one of the systems the interval coefficients stand
  // for. Each equation then scaled by a random power of ten when badly scaled.
  std::vector<Polynomial> equations;
  for (int k = 0; k < n; ++k) {
    Polynomial g = random_polynomial(rng, p, p.degree);
    if (p.kind.near_singular && k == n - 1) {
      // The first equation plus a small multiple of another: the root stays isolated, but the
      // Jacobian at it is within eps of singular.
      const double eps = std::pow(10.0, uniform(rng, -8, -3));
      g = equations.front() + Polynomial(Interval(eps)) * random_polynomial(rng, p, p.degree);
    }
    equations.push_back(g);
  }
  for (auto& g : equations) {
    Polynomial f = g - Polynomial(g.evaluate(p.point));
    if (p.kind.badly_scaled) f = Polynomial(Interval(std::pow(10.0, uniform_int(rng, -6, 6)))) * f;
    p.system.add_constraint({std::move(f), Relation::kEqual, 0});
  }
  return p;
}

// Newton's method in floating point on the midpoint system (the coefficients' midpoints),
// from `start`, for a fixed number of steps: the last iterate once its last steps are all
// within `settled` (per variable; near a singular root rounding keeps the steps from reaching
// the last place, so settling within the box is what is asked), else nothing.
std::optional<std::vector<double>> newton(const PolynomialSystem& system,
                                          const std::vector<std::vector<Polynomial>>& jacobian,
                                          const std::vector<double>& settled,
                                          std::vector<double> x) {
  const std::size_t n = x.size();
  int calm = 0;  // consecutive steps within `settled`
  for (int iteration = 0; iteration < 30; ++iteration) {
    Eigen::VectorXd f(n);
    Eigen::MatrixXd J(n, n);
    for (std::size_t i = 0; i < n; ++i) {
      f[i] = system.constraints()[i].polynomial.evaluate(x).mid();
      for (std::size_t j = 0; j < n; ++j) J(i, j) = jacobian[i][j].evaluate(x).mid();
    }
    const Eigen::VectorXd step = J.fullPivLu().solve(f);
    if (!step.allFinite()) return std::nullopt;
    bool small = true;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] -= step[i];
      if (std::fabs(step[i]) > settled[i]) small = false;
    }
    calm = small ? calm + 1 : 0;
  }
  if (calm < 5) return std::nullopt;
  return x;
}

struct Counts {
  long systems = 0, complete = 0, stopped = 0, lost = 0;
  long badly_scaled = 0, near_boundary = 0, near_singular = 0, variables = 0;
  long planted_certified = 0, solution_boxes = 0, certified = 0;
  long certified_without_root = 0, duplicate_roots = 0;
  int largest = 0;
};

void check_system(const PlantedSystem& p, const SolverOptions& options, Counts& counts, long index,
                  bool verbose) {
  const std::size_t n = p.point.size();
  const LiftedSystem lifted = lift(to_normal_form(p.system));
  const auto begin = std::chrono::steady_clock::now();
  const SolveResult result = solve(lifted, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ++counts.systems;
  counts.variables += static_cast<long>(n);
  counts.largest = std::max(counts.largest, static_cast<int>(n));
  counts.badly_scaled += p.kind.badly_scaled;
  counts.near_boundary += p.kind.near_boundary;
  counts.near_singular += p.kind.near_singular;
  const bool complete = result.status == SolveStatus::kComplete;
  (complete ? counts.complete : counts.stopped) += 1;
  counts.solution_boxes += static_cast<long>(result.solutions.size());
  bool covered = false;
  for (const auto& s : result.solutions)
    if (holds_point(s.box, p.point)) {
      covered = true;
      if (s.certified) ++counts.planted_certified;
    }
  if (!complete)
    for (const auto& b : result.open_boxes) covered = covered || holds_point(b, p.point);
  auto report = [&](const char* what) {
    std::printf("system %ld (seed offset): %s; %zu variables, degree %d%s%s%s\n", index, what, n,
                p.degree, p.kind.badly_scaled ? ", badly scaled" : "",
                p.kind.near_boundary ? ", near the boundary" : "",
                p.kind.near_singular ? ", near-singular" : "");
    std::printf("  planted:");
    for (double x : p.point) std::printf(" %.17g", x);
    std::printf("\n");
  };
  if (!covered) {
    ++counts.lost;
    report("PLANTED SOLUTION LOST");
  }
  // Every certified box holds a root. The one holding the planted point does (an exact root of
  // one member of the interval system); any other must hold a zero of every equation's
  // interval enclosure and Newton from its midpoint must settle in it, both up to a tolerance
  // tol: floating-point Newton near a root within 1e-8 of singular is only good to about
  // 1e-8 of the scale, while the boxes are a few units in the last place wide. No two
  // certified boxes may overlap or hold one root (within tol).
  std::vector<std::vector<Polynomial>> jacobian(n, std::vector<Polynomial>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      jacobian[i][j] = derivative(p.system.constraints()[i].polynomial, static_cast<int>(j));
  std::vector<std::vector<double>> roots;
  std::vector<const Box*> boxes;
  for (const auto& s : result.solutions) {
    if (!s.certified) continue;
    ++counts.certified;
    std::vector<double> mid(n), tol(n);
    Box grown(n);
    for (std::size_t i = 0; i < n; ++i) {
      mid[i] = s.box[i].mid();
      tol[i] = 0.01 * s.box[i].width() + 1e-6 * (std::fabs(mid[i]) + p.scale[i]);
      grown[i] = Interval(s.box[i].lo() - tol[i], s.box[i].hi() + tol[i]);
    }
    std::optional<std::vector<double>> root;
    if (holds_point(s.box, p.point)) {
      root = p.point;
    } else {
      bool zero = true;
      for (const auto& c : p.system.constraints())
        zero = zero && c.polynomial.evaluate(grown).contains(0.0);
      if (zero) root = newton(p.system, jacobian, tol, mid);
      if (root && !holds_point(grown, *root)) root.reset();
    }
    if (!root) {
      ++counts.certified_without_root;
      report("CERTIFIED BOX WITHOUT A ROOT (Newton)");
      for (std::size_t i = 0; i < n; ++i)
        std::printf("  x%zu in [%.17g, %.17g]\n", i, s.box[i].lo(), s.box[i].hi());
      continue;
    }
    for (std::size_t k = 0; k < roots.size(); ++k) {
      const bool same = boxes[k]->intersects(s.box);
      bool near = true;
      for (std::size_t i = 0; near && i < n; ++i)
        near = std::fabs(roots[k][i] - (*root)[i]) <= tol[i];
      if (same || near) {
        ++counts.duplicate_roots;
        report("ROOT CERTIFIED TWICE");
      }
    }
    roots.push_back(*root);
    boxes.push_back(&s.box);
  }
  if (verbose)
    std::printf(
        "system %ld: %zu variables, degree %d, %s, %zu boxes (%zu roots certified), %.3f s\n",
        index, n, p.degree, complete ? "complete" : "stopped", result.solutions.size(),
        roots.size(), seconds);
}

}  // namespace

int main(int argc, char** argv) {
  long systems = 40, grasps = 1, general_grasps = 1;
  unsigned long seed = 28;
  int max_variables = 6;
  double time_limit = 20;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "stress: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--systems")
      systems = std::atol(value());
    else if (a == "--grasps")
      grasps = std::atol(value());
    else if (a == "--general-grasps")
      general_grasps = std::atol(value());
    else if (a == "--seed")
      seed = std::strtoul(value(), nullptr, 10);
    else if (a == "--max-variables")
      max_variables = std::atoi(value());
    else if (a == "--time-limit")
      time_limit = std::atof(value());
    else if (a == "--verbose")
      verbose = true;
    else if (a == "--long") {
      systems = 10000;
      grasps = 1000;
      general_grasps = 1000;
      max_variables = 12;
    } else {
      std::fprintf(stderr,
                   "usage: stress [--systems N] [--grasps M] [--general-grasps G] [--seed S] "
                   "[--max-variables V] [--time-limit T] [--long] [--verbose]\n");
      return 2;
    }
  }
  if (max_variables < 2) max_variables = 2;
  const auto start = std::chrono::steady_clock::now();
  Counts counts;
  Rng rng(seed);
  SolverOptions options;
  options.search.time_limit =
      time_limit;  // a stopped search is counted, and checked on its open boxes
  for (long k = 0; k < systems; ++k) {
    const PlantedSystem p = planted_system(rng, max_variables);
    check_system(p, options, counts, k, verbose);
  }
  const double system_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "planted systems: %ld tried (seed %lu, 2-%d variables, %d at most, %.1f on average; "
      "degree <= 4; %ld badly scaled, %ld near the boundary, %ld near-singular), %ld complete, "
      "%ld stopped at %.0f s\n",
      counts.systems, seed, max_variables, counts.largest,
      counts.systems ? double(counts.variables) / counts.systems : 0.0, counts.badly_scaled,
      counts.near_boundary, counts.near_singular, counts.complete, counts.stopped, time_limit);
  std::printf(
      "  planted solutions lost: %ld; in a certified box: %ld; solution boxes %ld, certified %ld; "
      "certified without a root: %ld; roots certified twice: %ld; %.1f s\n",
      counts.lost, counts.planted_certified, counts.solution_boxes, counts.certified,
      counts.certified_without_root, counts.duplicate_roots, system_seconds);
  const GraspStressCounts g = stress_grasps(grasps, seed, verbose);
  if (grasps > 0)
    std::printf(
        "planted grasps: %ld tried (%ld with a joint at a limit), %ld complete, %ld stopped; "
        "planted configurations lost: %ld; certified %ld, certified but not a grasp: %ld, "
        "certified twice: %ld; %.1f s\n",
        g.tried, g.at_limits, g.complete, g.stopped, g.lost, g.certified, g.certified_not_grasp,
        g.duplicates, g.seconds);
  const GraspStressCounts h = stress_general_grasps(general_grasps, seed, verbose);
  if (general_grasps > 0)
    std::printf(
        "planted grasps of general fingers: %ld tried (%ld with a joint at a limit; %ld more not "
        "isolated by their couplings, skipped), %ld complete, %ld stopped; planted configurations "
        "lost: %ld; certified %ld, certified but not a grasp: %ld, certified twice: %ld; %.1f s\n",
        h.tried, h.at_limits, h.not_isolated, h.complete, h.stopped, h.lost, h.certified,
        h.certified_not_grasp, h.duplicates, h.seconds);
  // CLP aborts that GuardedSimplex turned into LPs that gave nothing (each also printed by
  // CLP's failed assertion on stderr).
  std::printf("LP solver aborts contained: %ld\n", contained_simplex_aborts());
  const bool failed = counts.lost || counts.certified_without_root || counts.duplicate_roots ||
                      g.lost || g.certified_not_grasp || g.duplicates || h.lost ||
                      h.certified_not_grasp || h.duplicates;
  return failed ? 1 : 0;
}
