#include "allgrasp/system/MinibexWriter.hpp"

#include <algorithm>
#include <cctype>
#include <ostream>
#include <regex>
#include <set>
#include <sstream>

#include "allgrasp/interval/DecimalConversion.hpp"

namespace allgrasp {

namespace {

std::string bound_text(double x, bool lower) {
  return lower ? format_lower_bound(x) : format_upper_bound(x);
}

std::string domain_text(const Interval& d) {
  const auto [lo, hi] = format_bounds(d);
  return "[" + lo + ", " + hi + "]";
}

// A run of variables name[0], name[1], ... (or name[i][j]) read from one vector declaration.
struct Group {
  std::string base;
  std::vector<int> dimensions;  // empty: a scalar
  std::size_t first = 0, count = 1;
};

// Splits "x[3]" into ("x", {3}), "x[1][2]" into ("x", {1, 2}), "x" into ("x", {}).
std::pair<std::string, std::vector<int>> split_name(const std::string& name) {
  static const std::regex pattern(R"(([A-Za-z_][A-Za-z0-9_]*)((\[[0-9]+\])*))");
  std::smatch m;
  if (!std::regex_match(name, m, pattern)) return {name, {}};
  std::vector<int> index;
  static const std::regex part(R"(\[([0-9]+)\])");
  const std::string rest = m[2].str();
  for (auto it = std::sregex_iterator(rest.begin(), rest.end(), part); it != std::sregex_iterator();
       ++it)
    index.push_back(std::stoi((*it)[1].str()));
  return {m[1].str(), index};
}

std::vector<Group> group_variables(const PolynomialSystem& system) {
  std::vector<Group> groups;
  const auto& vars = system.variables();
  std::size_t i = 0;
  while (i < vars.size()) {
    auto [base, index] = split_name(vars[i].name);
    Group g{base, {}, i, 1};
    if (!index.empty() && std::all_of(index.begin(), index.end(), [](int k) { return k == 0; })) {
      // Extend while the names run through the row-major order of some dimensions.
      std::vector<std::vector<int>> seen{index};
      std::size_t j = i + 1;
      while (j < vars.size()) {
        auto [b, idx] = split_name(vars[j].name);
        if (b != base || idx.size() != index.size()) break;
        seen.push_back(idx);
        ++j;
      }
      std::vector<int> dims(index.size(), 0);
      for (const auto& s : seen)
        for (std::size_t k = 0; k < s.size(); ++k) dims[k] = std::max(dims[k], s[k] + 1);
      std::size_t total = 1;
      for (int d : dims) total *= static_cast<std::size_t>(d);
      bool row_major = total == seen.size();
      for (std::size_t n = 0; row_major && n < seen.size(); ++n) {
        std::size_t flat = 0;
        for (std::size_t k = 0; k < dims.size(); ++k) flat = flat * dims[k] + seen[n][k];
        row_major = flat == n;
      }
      if (row_major) {
        g.dimensions = dims;
        g.count = seen.size();
      }
    }
    groups.push_back(g);
    i += g.count;
  }
  return groups;
}

// An identifier for a name Minibex cannot declare: "q[2][1]" -> "q_2_1".
std::string identifier_for(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_')
      out += c;
    else if (c == '[')
      out += '_';
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "v_" + out;
  return out;
}

}  // namespace

void write_minibex(std::ostream& out, const PolynomialSystem& system, const std::string& title) {
  if (!title.empty()) out << "// " << title << "\n";
  out << "Variables\n";
  const auto& vars = system.variables();
  const std::vector<Group> groups = group_variables(system);
  // A scalar whose name is not an identifier (a component "q[2]" left alone when the rest of
  // its vector became angles) is declared under an identifier that a "//@name" pragma maps
  // back to the name.
  std::vector<std::string> written(vars.size());
  std::set<std::string> taken;
  for (std::size_t i = 0; i < vars.size(); ++i) taken.insert(written[i] = vars[i].name);
  for (const Group& g : groups) taken.insert(g.base);
  static const std::regex identifier(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::vector<std::string> component_domains;
  for (const Group& g : groups) {
    Interval domain = vars[g.first].domain;
    for (std::size_t k = 1; k < g.count; ++k) domain = hull(domain, vars[g.first + k].domain);
    std::string declared = g.base;
    const bool alias = g.dimensions.empty() && !std::regex_match(vars[g.first].name, identifier);
    if (alias) {
      declared = identifier_for(vars[g.first].name);
      while (taken.count(declared)) declared += "_";
      taken.insert(declared);
      written[g.first] = declared;
    }
    out << "  " << declared;
    for (int d : g.dimensions) out << "[" << d << "]";
    out << " in " << domain_text(domain) << ";\n";
    if (alias) out << "//@name " << declared << " " << vars[g.first].name << "\n";
    // A component narrower than its vector keeps its own domain in a pragma.
    for (std::size_t k = 0; k < g.count; ++k) {
      const Interval& dk = vars[g.first + k].domain;
      if (!(dk == domain))
        component_domains.push_back("//@domain " + vars[g.first + k].name + " " +
                                    bound_text(dk.lo(), true) + " " + bound_text(dk.hi(), false));
    }
  }
  for (const auto& line : component_domains) out << line << "\n";
  for (const auto& a : system.angles())
    out << "//@angle " << a.name << " " << system.name_of(a.cosine) << " " << system.name_of(a.sine)
        << " " << bound_text(a.domain.lo(), true) << " " << bound_text(a.domain.hi(), false)
        << "\n";
  if (!system.constraints().empty()) out << "Constraints\n";
  auto name = [&](int v) { return written[v]; };
  for (const auto& c : system.constraints())
    out << "  " << c.polynomial.to_string(name) << " " << to_string(c.relation) << " 0;\n";
  out << "end\n";
}

std::string to_minibex(const PolynomialSystem& system, const std::string& title) {
  std::ostringstream out;
  write_minibex(out, system, title);
  return out.str();
}

}  // namespace allgrasp
