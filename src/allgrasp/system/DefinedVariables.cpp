#include "allgrasp/system/DefinedVariables.hpp"

#include <vector>

namespace allgrasp {

namespace {

// v occurs in exactly one term of p, as v itself with a nonzero point coefficient.
bool occurs_only_linearly(const Polynomial& p, int v) {
  int terms = 0;
  bool plain = false;
  for (const auto& [m, c] : p.terms()) {
    if (m.exponent_of(v) == 0) continue;
    ++terms;
    plain = m.degree() == 1 && c.is_point() && c.lo() != 0;
  }
  return terms == 1 && plain;
}

}  // namespace

PolynomialSystem with_defined_variables(const PolynomialSystem& system) {
  const int n = static_cast<int>(system.size());
  std::vector<char> candidate(static_cast<std::size_t>(n), 0);
  for (int v = 0; v < n; ++v) candidate[v] = system.variable(v).role == VariableRole::kOriginal;
  for (const auto& a : system.angles()) candidate[a.cosine] = candidate[a.sine] = 0;
  // definition[v]: the equation that defines v (-1: none).
  std::vector<int> definition(static_cast<std::size_t>(n), -1);
  const auto& constraints = system.constraints();
  // Would defining v by constraint k make v depend on itself? A depth-first walk through the
  // definitions, with an explicit stack (definition chains can be long) and one visit mark
  // per variable, stamped per query rather than cleared.
  std::vector<int> visited(static_cast<std::size_t>(n), -1), stack;
  int query = 0;
  auto depends_on = [&](int k, int v) {
    ++query;
    stack.clear();
    for (int u : constraints[k].polynomial.variables())
      if (u != v) stack.push_back(u);
    while (!stack.empty()) {
      const int w = stack.back();
      stack.pop_back();
      if (w == v) return true;
      if (visited[w] == query) continue;
      visited[w] = query;
      if (definition[w] < 0) continue;
      for (int u : constraints[definition[w]].polynomial.variables())
        if (u != w) stack.push_back(u);
    }
    return false;
  };
  bool any = false;
  for (int k = 0; k < static_cast<int>(constraints.size()); ++k) {
    const Constraint& c = constraints[k];
    if (c.relation != Relation::kEqual || c.polynomial.degree() < 2) continue;
    const std::vector<int> variables = c.polynomial.variables();
    for (auto it = variables.rbegin(); it != variables.rend(); ++it) {
      const int v = *it;
      if (!candidate[v] || definition[v] >= 0 || !occurs_only_linearly(c.polynomial, v) ||
          depends_on(k, v))
        continue;
      definition[v] = k;
      any = true;
      break;
    }
  }
  if (!any) return system;

  // Original variables first, then the defined ones, then the rest, each in its order.
  std::vector<int> order, new_index(static_cast<std::size_t>(n), -1);
  for (int v = 0; v < n; ++v)
    if (system.variable(v).role == VariableRole::kOriginal && definition[v] < 0) order.push_back(v);
  for (int v = 0; v < n; ++v)
    if (definition[v] >= 0) order.push_back(v);
  for (int v = 0; v < n; ++v)
    if (system.variable(v).role != VariableRole::kOriginal) order.push_back(v);
  PolynomialSystem out;
  for (int v : order) {
    Variable variable = system.variable(v);
    if (definition[v] >= 0) variable.role = VariableRole::kDefined;
    new_index[v] = out.add_variable(std::move(variable));
  }
  for (const Constraint& c : constraints)
    out.add_constraint({renumbered(c.polynomial, new_index), c.relation, c.line});
  for (const AngleVariable& a : system.angles())
    out.add_angle({a.name, a.domain, new_index[a.cosine], new_index[a.sine]});
  return out;
}

}  // namespace allgrasp
