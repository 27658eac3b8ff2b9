// PHCpack's side of the peer benchmark (bench/peer_suite.sh). PHCpack's blackbox solver
// (`phc -b`, polyhedral homotopies) finds every isolated complex solution of a square
// polynomial system; this tool writes a Minibex file's system in PHC's input format and, from
// phc's output, counts the real solutions inside the file's domain that satisfy every
// constraint of the file, so that the count compares with allgrasp's and IBEX's.
//
//   minibex_to_phc SYSTEM.mbx                      the system, PHC format, on standard output
//   minibex_to_phc SYSTEM.mbx --count PHC_OUTPUT   "real N complex M": distinct real solutions in
//                                                  the domain, and all solutions phc reported
//
// Variables are written x1..xn in the order of the file's (cosines and sines of angles as the
// reader makes them). Interval coefficients (decimals enclosed by two doubles) are written as
// their midpoints. With more equations than variables, the system is squared up by adding
// random combinations of the extra equations to the first n (randomization, Sommese and
// Wampler, "The numerical solution of systems of polynomials", 2005, section 13.5): every
// isolated solution stays one, and the spurious ones it adds fail the original equations,
// which the count checks.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"

using namespace allgrasp;

namespace {

// The file read as plain polynomials in its own variables (no named sums, no defined
// variables): the system PHC should see.
PolynomialSystem read(const std::string& path) {
  MinibexOptions options;
  options.name_powered_sums = false;
  options.defined_variables = false;
  return read_minibex_file(path, options);
}

std::vector<Polynomial> equations_of(const PolynomialSystem& system) {
  std::vector<Polynomial> out;
  for (const auto& c : system.constraints())
    if (c.relation == Relation::kEqual) out.push_back(c.polynomial);
  return out;
}

std::string phc_text(const Polynomial& p) {
  std::string out;
  char number[64];
  for (const auto& [monomial, coefficient] : p.terms()) {
    const double c = coefficient.mid();
    std::snprintf(number, sizeof number, "%.17E", std::fabs(c));
    out += out.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ");
    out += number;
    for (const auto& [variable, exponent] : monomial.factors()) {
      out += "*x" + std::to_string(variable + 1);
      if (exponent > 1) out += "^" + std::to_string(exponent);
    }
  }
  return out.empty() ? "0" : out;
}

int write_phc(const PolynomialSystem& system) {
  std::vector<Polynomial> equations = equations_of(system);
  const std::size_t n = system.size(), m = equations.size();
  if (m < n)
    throw InputError("", std::to_string(m) + " equations in " + std::to_string(n) +
                             " variables: PHCpack's count of isolated solutions needs at least " +
                             "as many equations as variables");
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> coefficient(-1, 1);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = n; i < m; ++i)
      equations[k] += Polynomial(Interval(coefficient(rng))) * equations[i];
  std::printf("%zu\n", n);
  for (std::size_t k = 0; k < n; ++k) std::printf("%s;\n", phc_text(equations[k]).c_str());
  return 0;
}

// The solutions phc wrote last ("THE SOLUTIONS :" and the blocks after it), each as the real
// and imaginary parts of x1..xn.
struct Complex {
  std::vector<double> re, im;
};

std::vector<Complex> phc_solutions(const std::string& path, std::size_t n) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read phc's output");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::size_t start = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind("THE SOLUTIONS", 0) == 0) start = i;
  if (start == lines.size()) throw InputError(path, "no \"THE SOLUTIONS\" section");
  std::vector<Complex> solutions;
  Complex current{std::vector<double>(n, NAN), std::vector<double>(n, NAN)};
  for (std::size_t i = start + 1; i < lines.size(); ++i) {
    std::istringstream words(lines[i]);
    std::string name, colon;
    double re = 0, im = 0;
    if (lines[i].rfind("== err", 0) == 0) {
      solutions.push_back(current);
      current = {std::vector<double>(n, NAN), std::vector<double>(n, NAN)};
    } else if (words >> name >> colon >> re >> im && colon == ":" && name.size() > 1 &&
               name[0] == 'x') {
      const std::size_t k = std::stoul(name.substr(1));
      if (k < 1 || k > n) throw InputError(path, "unknown variable " + name);
      current.re[k - 1] = re;
      current.im[k - 1] = im;
    }
  }
  return solutions;
}

// A real solution of the file's system: imaginary parts negligible, inside the domain and
// every constraint satisfied, each to a tolerance relative to the magnitudes involved.
bool real_solution(const PolynomialSystem& system, const Complex& z, std::vector<double>& x) {
  const std::size_t n = system.size();
  x.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(z.re[k]) || !std::isfinite(z.im[k])) return false;
    if (std::fabs(z.im[k]) > 1e-8 * (1 + std::fabs(z.re[k]))) return false;
    x[k] = z.re[k];
    const Interval& d = system.variable(static_cast<int>(k)).domain;
    const double slack = 1e-8 * (1 + std::fabs(x[k]));
    if (x[k] < d.lo() - slack || x[k] > d.hi() + slack) return false;
  }
  for (const auto& c : system.constraints()) {
    double value = 0, size = 1;
    for (const auto& [monomial, coefficient] : c.polynomial.terms()) {
      const double t = coefficient.mid() * monomial.evaluate(x).mid();
      value += t;
      size += std::fabs(t);
    }
    const double tolerance = 1e-7 * size;
    if (c.relation == Relation::kEqual && std::fabs(value) > tolerance) return false;
    if (c.relation == Relation::kLessEqual && value > tolerance) return false;
    if (c.relation == Relation::kGreaterEqual && value < -tolerance) return false;
  }
  return true;
}

int count(const PolynomialSystem& system, const std::string& phc_output) {
  const auto solutions = phc_solutions(phc_output, system.size());
  std::vector<std::vector<double>> distinct;
  std::vector<double> x;
  for (const auto& z : solutions) {
    if (!real_solution(system, z, x)) continue;
    bool known = false;
    for (const auto& y : distinct) {
      double d = 0;
      for (std::size_t k = 0; k < x.size(); ++k)
        d = std::max(d, std::fabs(x[k] - y[k]) / (1 + std::fabs(y[k])));
      if (d < 1e-6) known = true;
    }
    if (!known) distinct.push_back(x);
  }
  std::printf("real %zu complex %zu\n", distinct.size(), solutions.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: minibex_to_phc SYSTEM.mbx [--count PHC_OUTPUT]\n";
  if (!(argc == 2 || (argc == 4 && std::string(argv[2]) == "--count"))) {
    std::fputs(usage.c_str(), stderr);
    return 2;
  }
  try {
    const PolynomialSystem system = read(argv[1]);
    return argc == 2 ? write_phc(system) : count(system, argv[3]);
  } catch (const InputError& e) {
    const std::string message =
        e.where().empty() ? std::string(argv[1]) + ": " + e.problem() : std::string(e.what());
    std::fprintf(stderr, "minibex_to_phc: %s\n", message.c_str());
    return 2;
  }
}
