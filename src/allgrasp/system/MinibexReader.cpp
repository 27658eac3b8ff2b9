#include "allgrasp/system/MinibexReader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "allgrasp/interval/DecimalConversion.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/DefinedVariables.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexLexer.hpp"

namespace allgrasp {

namespace {

using minibex::Token;
using minibex::TokenKind;

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Functions of IBEX that are not polynomial: named in the error so the user knows why.
const std::set<std::string> kUnsupportedFunctions = {
    "exp",  "log",   "ln",    "tan",     "acos",  "asin", "atan", "atan2", "cosh",
    "sinh", "tanh",  "acosh", "asinh",   "atanh", "sqrt", "abs",  "max",   "min",
    "sign", "floor", "ceil",  "integer", "chi",   "diff", "inf",  "sup",   "mid"};
const std::set<std::string> kUnsupportedKeywords = {"function", "return", "for", "minimize",
                                                    "inf",      "sup",    "mid"};

struct VariableGroup {
  int first = 0;                // index of component 0 in the parsed variable list
  std::vector<int> dimensions;  // empty for a scalar
  int size() const {
    int n = 1;
    for (int d : dimensions) n *= d;
    return n;
  }
};

struct Angle {
  int cosine = -1, sine = -1;  // indices in the parsed variable list
  int line = 0;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string file, MinibexOptions options)
      : tokens_(std::move(tokens)), file_(std::move(file)), options_(options) {}

  PolynomialSystem parse() {
    if (peek().kind == TokenKind::kEnd)
      throw InputError(file_, "empty file: expected a 'Variables' section");
    skip_pragmas();
    refuse_keyword();  // e.g. 'function' definitions, which come before the sections
    if (is_keyword("constants")) {
      advance();
      parse_constants();
    }
    if (!is_keyword("variables")) fail_here("expected 'Variables'");
    advance();
    parse_variables();
    if (is_keyword("constraints")) {
      advance();
      parse_constraints();
    }
    if (!is_keyword("end")) {
      if (peek().kind == TokenKind::kEnd)
        fail_at(previous().line, "missing 'end' at the end of the file");
      fail_here("expected 'end'");
    }
    advance();
    skip_pragmas();
    if (peek().kind != TokenKind::kEnd) fail_here("text after 'end'");
    return finish();
  }

 private:
  // ---- tokens -------------------------------------------------------------------------------
  const Token& peek(int ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const Token& previous() const { return tokens_[pos_ == 0 ? 0 : pos_ - 1]; }
  const Token& advance() {
    const Token& t = tokens_[pos_];
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool is_symbol(std::string_view s, int ahead = 0) const {
    return peek(ahead).kind == TokenKind::kSymbol && peek(ahead).text == s;
  }
  bool is_keyword(std::string_view k) const {
    return peek().kind == TokenKind::kIdentifier && lowercase(peek().text) == k;
  }
  bool accept(std::string_view s) {
    if (!is_symbol(s)) return false;
    advance();
    return true;
  }
  static std::string describe(const Token& t) {
    switch (t.kind) {
      case TokenKind::kEnd:
        return "the end of the file";
      case TokenKind::kPragma:
        return "a '//@' comment";
      default:
        return "'" + t.text + "'";
    }
  }
  [[noreturn]] void fail_at(int line, const std::string& message) const {
    throw InputError(file_ + ":" + std::to_string(line), message);
  }
  [[noreturn]] void fail_here(const std::string& message) const {
    fail_at(peek().line, message + ", found " + describe(peek()));
  }
  void expect(std::string_view s, const std::string& context) {
    if (accept(s)) return;
    // A missing terminator belongs to the line of what came before it.
    const int line = (s == ";" && pos_ > 0) ? previous().line : peek().line;
    fail_at(line, "expected '" + std::string(s) + "' " + context + ", found " + describe(peek()));
  }
  void expect_terminator(const std::string& context) {
    if (accept(";") || accept(",")) return;
    expect(";", context);
  }
  std::string expect_identifier(const std::string& what) {
    if (peek().kind != TokenKind::kIdentifier) fail_here("expected " + what);
    return advance().text;
  }
  void skip_pragmas() {
    while (peek().kind == TokenKind::kPragma) apply_pragma(advance());
  }
  bool at_section_end() const {
    return is_keyword("variables") || is_keyword("constraints") || is_keyword("end") ||
           peek().kind == TokenKind::kEnd;
  }
  void refuse_keyword() const {
    if (peek().kind == TokenKind::kIdentifier && kUnsupportedKeywords.count(lowercase(peek().text)))
      fail_at(peek().line, "unsupported construct '" + peek().text +
                               "' (allgrasp reads the polynomial subset of Minibex)");
  }

  // ---- sections -----------------------------------------------------------------------------
  void parse_constants() {
    for (skip_pragmas(); !at_section_end(); skip_pragmas()) {
      refuse_keyword();
      const int line = peek().line;
      const std::string name = expect_identifier("a constant name");
      if (is_symbol("[")) fail_at(line, "unsupported construct: vector constant '" + name + "'");
      check_new_name(name, line);
      Interval value;
      if (accept("=")) {
        value = parse_constant_expression("the value of constant '" + name + "'");
      } else if (is_keyword("in")) {
        advance();
        value = parse_domain("constant '" + name + "'", line);
      } else {
        fail_here("expected '=' or 'in' after constant '" + name + "'");
      }
      constants_[name] = value;
      expect_terminator("after the constant '" + name + "'");
    }
  }

  void parse_variables() {
    for (skip_pragmas(); !at_section_end(); skip_pragmas()) {
      refuse_keyword();
      const int line = peek().line;
      const std::string name = expect_identifier("a variable name");
      check_new_name(name, line);
      VariableGroup group;
      group.first = static_cast<int>(variables_.size());
      while (accept("[")) {
        const Interval n = parse_constant_expression("the size of vector '" + name + "'");
        const int size = as_integer(n, line, "the size of vector '" + name + "'");
        if (size < 1) fail_at(line, "vector '" + name + "' must have a positive size");
        if (group.dimensions.size() == 2)
          fail_at(line, "unsupported construct: arrays of more than two dimensions");
        group.dimensions.push_back(size);
        expect("]", "after the size of vector '" + name + "'");
      }
      // The product in 64 bits: two dimensions of up to 1e9 each would overflow an int.
      long long components = 1;
      for (int d : group.dimensions) components *= d;
      if (components > 1'000'000) fail_at(line, "vector '" + name + "' is too large");
      Interval domain = Interval::entire();
      if (is_keyword("in")) {
        advance();
        domain = parse_domain("variable '" + name + "'", line);
      }
      for (int k = 0; k < group.size(); ++k)
        variables_.push_back({component_name(name, group, k), domain, VariableRole::kOriginal});
      groups_[name] = group;
      expect_terminator("after the declaration of '" + name + "'");
    }
    if (variables_.empty())
      fail_at(previous().line, "the 'Variables' section declares no variable");
  }

  void parse_constraints() {
    for (skip_pragmas(); !at_section_end(); skip_pragmas()) {
      refuse_keyword();
      const int line = peek().line;
      Polynomial lhs = parse_expression();
      Relation relation;
      if (accept("=") || accept("=="))
        relation = Relation::kEqual;
      else if (accept("<=") || accept("<"))
        relation = Relation::kLessEqual;
      else if (accept(">=") || accept(">"))
        relation = Relation::kGreaterEqual;
      else
        fail_here("expected '=', '<=' or '>=' in the constraint");
      Polynomial rhs = parse_expression();
      lhs = keep_named_sums(lhs - rhs, line);
      if (lhs.is_constant()) {
        // A constraint without variables is either always true or makes the system empty;
        // keep it (the solver sees an infeasible constant) rather than hiding it.
      }
      constraints_.push_back({std::move(lhs), relation, line});
      expect(";", "after the constraint");
    }
  }

  // ---- pragmas written by allgrasp ----------------------------------------------------------
  void apply_pragma(const Token& t) {
    std::istringstream in(t.text);
    std::string kind;
    in >> kind;
    if (kind == "angle") {
      // //@angle t cos_name sin_name lo hi
      std::string name, c, s, lo, hi;
      in >> name >> c >> s >> lo >> hi;
      const auto ci = index_of_name(c), si = index_of_name(s);
      const auto l = parse_bound_text(lo, true), h = parse_bound_text(hi, false);
      if (name.empty() || !ci || !si || !l || !h) fail_at(t.line, "malformed '//@angle' comment");
      pragma_angles_.push_back({name, Interval(*l, *h), *ci, *si});
      pragma_angle_lines_.push_back(t.line);
    } else if (kind == "domain") {
      // //@domain x[3] lo hi  (a vector component whose domain differs from its vector's)
      std::string name, lo, hi;
      in >> name >> lo >> hi;
      const auto i = index_of_name(name);
      const auto l = parse_bound_text(lo, true), h = parse_bound_text(hi, false);
      if (!i || !l || !h || *l > *h) fail_at(t.line, "malformed '//@domain' comment");
      variables_[*i].domain = intersect(variables_[*i].domain, Interval(*l, *h));
    } else if (kind == "name") {
      // //@name q_2 q[2]  (a variable declared under an identifier, named back)
      std::string alias, name;
      in >> alias;
      std::getline(in >> std::ws, name);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back())))
        name.pop_back();
      const auto i = index_of_name(alias);
      if (!i || name.empty() || index_of_name(name)) fail_at(t.line, "malformed '//@name' comment");
      variables_[*i].name = name;
    }
    // Other pragmas are comments to us.
  }
  std::optional<int> index_of_name(const std::string& name) const {
    for (std::size_t i = 0; i < variables_.size(); ++i)
      if (variables_[i].name == name) return static_cast<int>(i);
    return std::nullopt;
  }
  static std::optional<double> parse_bound_text(const std::string& text, bool lower) {
    if (text == "-oo") return -std::numeric_limits<double>::infinity();
    if (text == "oo" || text == "+oo") return std::numeric_limits<double>::infinity();
    const bool negative = !text.empty() && text[0] == '-';
    auto value =
        parse_decimal(negative ? std::string_view(text).substr(1) : std::string_view(text));
    if (!value) return std::nullopt;
    const Interval v = negative ? -*value : *value;
    return lower ? v.lo() : v.hi();
  }

  // ---- names --------------------------------------------------------------------------------
  void check_new_name(const std::string& name, int line) const {
    if (constants_.count(name) || groups_.count(name))
      fail_at(line, "'" + name + "' is declared twice");
    static const std::set<std::string> reserved = {"pi", "oo", "in", "cos", "sin", "sqr", "end"};
    if (reserved.count(lowercase(name)) || kUnsupportedFunctions.count(name))
      fail_at(line, "'" + name + "' is a reserved word and cannot be declared");
  }
  static std::string component_name(const std::string& name, const VariableGroup& g, int k) {
    if (g.dimensions.empty()) return name;
    if (g.dimensions.size() == 1) return name + "[" + std::to_string(k) + "]";
    return name + "[" + std::to_string(k / g.dimensions[1]) + "][" +
           std::to_string(k % g.dimensions[1]) + "]";
  }
  int as_integer(const Interval& value, int line, const std::string& what) const {
    if (!value.is_point() || value.lo() != std::floor(value.lo()) || std::fabs(value.lo()) > 1e9)
      fail_at(line, what + " must be an integer");
    return static_cast<int>(value.lo());
  }

  // ---- domains and constants ----------------------------------------------------------------
  Interval parse_constant_expression(const std::string& what) {
    const int line = peek().line;
    Polynomial p = parse_expression();
    if (!p.is_constant()) fail_at(line, what + " must be a constant expression");
    return p.constant();
  }
  double parse_bound(bool lower, const std::string& what) {
    const bool negative =
        is_symbol("-") && peek(1).kind == TokenKind::kIdentifier && peek(1).text == "oo";
    const bool positive =
        is_symbol("+") && peek(1).kind == TokenKind::kIdentifier && peek(1).text == "oo";
    if (negative || positive) advance();
    if (peek().kind == TokenKind::kIdentifier && peek().text == "oo") {
      advance();
      return negative ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    }
    const Interval v = parse_constant_expression(what);
    return lower ? v.lo() : v.hi();
  }
  Interval parse_domain(const std::string& what, int line) {
    if (accept("[")) {
      const double lo = parse_bound(true, "the lower bound of " + what);
      expect(",", "between the bounds of " + what);
      const double hi = parse_bound(false, "the upper bound of " + what);
      expect("]", "after the bounds of " + what);
      if (lo == std::numeric_limits<double>::infinity() ||
          hi == -std::numeric_limits<double>::infinity() || lo > hi)
        fail_at(line, "empty domain [" + format_double(lo) + ", " + format_double(hi) + "] for " +
                          what + " (the lower bound exceeds the upper one)");
      return Interval(lo, hi);
    }
    return parse_constant_expression("the domain of " + what);
  }

  // ---- expressions --------------------------------------------------------------------------
  void check_size(const Polynomial& p, int line) const {
    if (p.size() > options_.max_terms)
      fail_at(line, "the expansion of this expression exceeds " +
                        std::to_string(options_.max_terms) + " terms");
  }

  Polynomial parse_expression() {
    const int line = peek().line;
    Polynomial value = parse_term();
    while (is_symbol("+") || is_symbol("-")) {
      const bool minus = advance().text == "-";
      Polynomial t = parse_term();
      if (minus)
        value -= t;
      else
        value += t;
      check_size(value, line);
    }
    return value;
  }

  Polynomial parse_term() {
    const int line = peek().line;
    Polynomial value = parse_unary();
    while (is_symbol("*") || is_symbol("/")) {
      const bool divide = advance().text == "/";
      const int at = peek().line;
      Polynomial f = parse_unary();
      if (divide) {
        if (!f.is_constant())
          fail_at(at, "division by an expression of the variables is not polynomial");
        const Interval d = f.constant();
        if (d.contains(0.0)) fail_at(at, "division by zero");
        Polynomial q;
        for (const auto& [m, c] : value.terms()) q.add_term(c / d, m);
        value = std::move(q);
      } else {
        value = multiply_checked(value, f, line);
      }
      check_size(value, line);
    }
    return value;
  }

  // Every recursion of the expression grammar passes through parse_unary or parse_power:
  // bounding their depth keeps absurd nesting from overflowing the stack (each parenthesis
  // costs two levels, so 250 nested parentheses still read).
  class DepthGuard {
   public:
    explicit DepthGuard(const Parser& parser) : parser_(parser) {
      if (parser_.depth_ >= kMaxDepth)
        parser_.fail_at(parser_.peek().line, "expression nested too deeply");
      ++parser_.depth_;
    }
    ~DepthGuard() { --parser_.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;

   private:
    static constexpr int kMaxDepth = 500;
    const Parser& parser_;
  };

  Polynomial parse_unary() {
    const DepthGuard guard(*this);
    if (accept("-")) return -parse_unary();
    if (accept("+")) return parse_unary();
    return parse_power();
  }

  Polynomial parse_power() {
    const DepthGuard guard(*this);
    const int line = peek().line;
    Polynomial base = parse_primary();
    if (!accept("^")) return base;
    // The exponent: an integer constant, possibly signed or parenthesised.
    const Interval e = [&] {
      if (accept("-")) return -parse_power().constant();
      const int at = peek().line;
      Polynomial p = parse_power();
      if (!p.is_constant()) fail_at(at, "the exponent must be a constant integer");
      return p.constant();
    }();
    if (!e.is_point() || e.lo() != std::floor(e.lo()))
      fail_at(line, "the exponent must be an integer (found " + e.to_string() + ")");
    if (std::fabs(e.lo()) > options_.max_exponent)
      fail_at(line, "the exponent " + format_double(e.lo()) + " is too large (at most " +
                        std::to_string(options_.max_exponent) + ")");
    const int n = static_cast<int>(e.lo());
    if (base.is_constant()) return Polynomial(pow(base.constant(), n));
    if (n < 0)
      fail_at(line, "a negative power of an expression of the variables is not polynomial");
    if (n >= 2) base = named_if_a_sum(std::move(base), line);
    // Binary powering with the term limit checked before each product.
    Polynomial result(Interval(1.0));
    for (int k = n; k > 0;) {
      if (k & 1) result = multiply_checked(result, base, line);
      k >>= 1;
      if (k > 0) base = multiply_checked(base, base, line);
    }
    return result;
  }

  // A power of a sum over several variables, such as a squared distance (a + b x y + c z)^2,
  // is written as u^n with a new auxiliary variable u and the equation u = a + b x y + c z
  // (kept only where the constraint is a sum of such squares, keep_named_sums): expanded, its
  // relaxation has a product per pair of terms and loses that the square is never negative
  // (docs/benchmarks.md, "Named squared sums"). A linear sum stays expanded: the squares of the
  // variables it shares with other constraints cancel in the LP's linear combinations, as does
  // a one-variable sum, (x - a)^2, which is as tight expanded. Only over bounded variables: u's
  // domain comes from theirs, and a variable given no domain must stay bounded by the
  // constraints quadratic in it (DomainBounds), which an equation linear in it would hide.
  Polynomial named_if_a_sum(Polynomial base, int line) {
    if (!options_.name_powered_sums) return base;
    const std::vector<int> used = base.variables();
    if (base.size() < 2 || used.size() < 2 || base.degree() < 2) return base;
    for (int v : used)
      if (!variables_[v].domain.is_bounded()) return base;
    for (const auto& named : named_sums_)
      if (named.sum.terms() == base.terms()) return Polynomial::variable(named.variable);
    const int index = static_cast<int>(variables_.size());
    variables_.push_back({"", Interval::entire(), VariableRole::kAuxiliary});
    named_sums_.push_back({index, base, constraints_.size()});
    constraints_.push_back({Polynomial::variable(index) - base, Relation::kEqual, line});
    return Polynomial::variable(index);
  }

  const Polynomial* named_sum(int variable) const {
    for (const auto& named : named_sums_)
      if (named.variable == variable) return &named.sum;
    return nullptr;
  }

  // The constraint with its named sums, if each occurs only in even powers whose coefficients
  // have one sign (a sum of squares, bounded below, which the named form relaxes tightly);
  // otherwise with them expanded again: in a difference of squares such as Pramanik.bch's
  // -u^2 + v^2 + w^2 = 0 the expanded terms cancel (docs/benchmarks.md, "Named squared sums").
  Polynomial keep_named_sums(Polynomial p, int line) const {
    int sign = 0;
    bool convex = true, any = false;
    for (const auto& [m, c] : p.terms())
      for (const auto& [v, e] : m.factors()) {
        if (!named_sum(v)) continue;
        any = true;
        const int s = c.lo() > 0 ? 1 : c.hi() < 0 ? -1 : 0;
        if (m.factors().size() != 1 || e % 2 != 0 || s == 0 || (sign != 0 && s != sign))
          convex = false;
        sign = s;
      }
    if (!any || convex) return p;
    Polynomial expanded;
    for (const auto& [m, c] : p.terms()) {
      Polynomial term(c);
      for (const auto& [v, e] : m.factors()) {
        const Polynomial* sum = named_sum(v);
        const Polynomial factor = sum ? *sum : Polynomial::variable(v);
        for (int k = 0; k < e; ++k) term = multiply_checked(term, factor, line);
      }
      expanded += term;
      check_size(expanded, line);
    }
    return expanded;
  }

  Polynomial multiply_checked(const Polynomial& a, const Polynomial& b, int line) const {
    if (a.size() * b.size() > options_.max_terms)
      fail_at(line, "the expansion of this expression exceeds " +
                        std::to_string(options_.max_terms) + " terms");
    Polynomial product = a * b;
    check_size(product, line);
    return product;
  }

  Polynomial parse_primary() {
    const Token& t = peek();
    const int line = t.line;
    if (t.kind == TokenKind::kNumber) {
      advance();
      const auto value = parse_decimal(t.text);
      if (!value) fail_at(line, "malformed number '" + t.text + "'");
      return Polynomial(*value);
    }
    if (accept("(")) {
      Polynomial inner = parse_expression();
      expect(")", "to close '('");
      return inner;
    }
    if (accept("[")) {
      // An interval constant [a, b].
      const double lo = parse_bound(true, "an interval constant");
      expect(",", "inside the interval constant");
      const double hi = parse_bound(false, "an interval constant");
      expect("]", "after the interval constant");
      if (!(lo <= hi)) fail_at(line, "empty interval constant");
      return Polynomial(Interval(lo, hi));
    }
    if (t.kind != TokenKind::kIdentifier) fail_here("expected an expression");
    const std::string name = advance().text;
    if (is_symbol("(") && !groups_.count(name)) return parse_call(name, line);
    if (auto it = constants_.find(name); it != constants_.end()) return Polynomial(it->second);
    if (auto it = groups_.find(name); it != groups_.end()) {
      const int index = parse_component(name, it->second, line);
      return Polynomial::variable(index);
    }
    if (name == "pi") return Polynomial(Interval::pi());
    if (name == "oo") fail_at(line, "'oo' (infinity) is only allowed as a domain bound");
    fail_at(line, "unknown variable or constant '" + name + "'");
  }

  int parse_component(const std::string& name, const VariableGroup& g, int line) {
    if (g.dimensions.empty()) return g.first;
    std::vector<int> index;
    if (accept("(")) {  // one-based: x(1), x(i, j)
      do {
        index.push_back(as_integer(parse_constant_expression("an index of '" + name + "'"), line,
                                   "an index of '" + name + "'") -
                        1);
      } while (accept(","));
      expect(")", "after the index of '" + name + "'");
    } else {
      while (accept("[")) {  // zero-based: x[0], x[i][j]
        index.push_back(as_integer(parse_constant_expression("an index of '" + name + "'"), line,
                                   "an index of '" + name + "'"));
        expect("]", "after the index of '" + name + "'");
      }
    }
    if (index.empty())
      fail_at(line, "unsupported construct: the whole vector '" + name +
                        "' in an expression (use its components)");
    if (index.size() != g.dimensions.size())
      fail_at(line, "'" + name + "' has " + std::to_string(g.dimensions.size()) +
                        " dimension(s), indexed with " + std::to_string(index.size()));
    int flat = 0;
    for (std::size_t k = 0; k < index.size(); ++k) {
      if (index[k] < 0 || index[k] >= g.dimensions[k])
        fail_at(line, "index out of range for '" + name + "' (size " +
                          std::to_string(g.dimensions[k]) + ")");
      flat = flat * g.dimensions[k] + index[k];
    }
    return g.first + flat;
  }

  Polynomial parse_call(const std::string& name, int line) {
    const std::string lower = lowercase(name);
    if (lower != "cos" && lower != "sin" && lower != "sqr") {
      if (kUnsupportedFunctions.count(lower))
        fail_at(line, "unsupported function '" + name +
                          "' (allgrasp reads the polynomial subset of Minibex)");
      fail_at(line, "unknown function '" + name + "'");
    }
    expect("(", "after '" + name + "'");
    Polynomial argument = parse_expression();
    expect(")", "to close '" + name + "('");
    if (lower == "sqr") {
      argument = named_if_a_sum(std::move(argument), line);
      return multiply_checked(argument, argument, line);
    }
    if (argument.is_constant())
      return Polynomial(lower == "cos" ? cos(argument.constant()) : sin(argument.constant()));
    // Only the angle itself: one term, coefficient exactly 1, degree 1.
    const bool plain_variable = argument.size() == 1 &&
                                argument.terms().begin()->first.degree() == 1 &&
                                argument.terms().begin()->second == Interval(1.0);
    if (!plain_variable)
      fail_at(line, "unsupported construct: " + name +
                        " of an expression (only cos and sin of a variable, or of a constant)");
    const int t = argument.terms().begin()->first.factors().front().first;
    if (t >= static_cast<int>(variables_.size()) || variables_[t].role != VariableRole::kOriginal ||
        substitutes_.count(t))
      fail_at(line, "unsupported construct: " + name + " of a cosine/sine variable");
    Angle& angle = angle_for(t, line);
    return Polynomial::variable(lower == "cos" ? angle.cosine : angle.sine);
  }

  Angle& angle_for(int t, int line) {
    auto [it, inserted] = angles_.try_emplace(t);
    if (inserted) {
      it->second.line = line;
      it->second.cosine = static_cast<int>(variables_.size());
      variables_.push_back({"", Interval(-1, 1), VariableRole::kOriginal});
      it->second.sine = static_cast<int>(variables_.size());
      variables_.push_back({"", Interval(-1, 1), VariableRole::kOriginal});
      substitutes_.insert(it->second.cosine);
      substitutes_.insert(it->second.sine);
    }
    return it->second;
  }

  // ---- the final system ---------------------------------------------------------------------
  std::string fresh_name(const std::string& wanted) const {
    auto taken = [&](const std::string& n) {
      return std::any_of(variables_.begin(), variables_.end(),
                         [&](const Variable& v) { return v.name == n; }) ||
             constants_.count(n) || groups_.count(n);
    };
    std::string n = wanted;
    while (taken(n)) n += "_";
    return n;
  }
  static std::string identifier_of(const std::string& name) {
    std::string out;
    for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out;
  }

  PolynomialSystem finish() {
    // An angle variable used outside cos/sin cannot be substituted.
    for (const auto& c : constraints_)
      for (int v : c.polynomial.variables())
        if (angles_.count(v))
          fail_at(
              c.line,
              "variable '" + variables_[v].name +
                  "' appears both inside cos/sin and outside it; only one of the two is supported");
    // Final order: each substituted angle t is replaced, in place, by its cosine and sine.
    std::vector<int> new_index(variables_.size(), -1);
    PolynomialSystem system;
    for (int i = 0; i < static_cast<int>(variables_.size()); ++i) {
      if (substitutes_.count(i) || variables_[i].role != VariableRole::kOriginal) continue;
      if (auto it = angles_.find(i); it != angles_.end()) {
        const std::string base = identifier_of(variables_[i].name);
        const int line = it->second.line;
        AngleVariable a = add_angle(system, variables_[i].name, variables_[i].domain,
                                    fresh_name("cos_" + base), fresh_name("sin_" + base), line);
        new_index[it->second.cosine] = a.cosine;
        new_index[it->second.sine] = a.sine;
        continue;
      }
      new_index[i] = system.add_variable(variables_[i]);
    }
    auto remap = [&](const Polynomial& p) { return renumbered(p, new_index); };
    // The named sums after every original variable. One that every constraint using it
    // expanded again is left out, with its definition; one that a kept sum is defined from
    // stays (latest first: a definition only refers to earlier sums).
    std::vector<char> referenced(variables_.size(), 0);
    std::vector<int> defines(constraints_.size(), -1);  // the sum a constraint defines
    for (const auto& named : named_sums_) defines[named.definition] = named.variable;
    for (std::size_t k = 0; k < constraints_.size(); ++k)
      if (defines[k] < 0)
        for (int v : constraints_[k].polynomial.variables()) referenced[v] = 1;
    for (auto it = named_sums_.rbegin(); it != named_sums_.rend(); ++it)
      if (referenced[it->variable])
        for (int v : it->sum.variables()) referenced[v] = 1;
    // Each with the range of its sum over the domains (earlier sums' included) as its own.
    int named = 0;
    for (const auto& n : named_sums_) {
      if (!referenced[n.variable]) continue;
      new_index[n.variable] =
          system.add_variable({fresh_name("_sum" + std::to_string(named++)),
                               remap(n.sum).evaluate(system.domain()), VariableRole::kAuxiliary});
    }
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
      const Constraint& c = constraints_[k];
      if (defines[k] >= 0 && new_index[defines[k]] < 0) continue;
      system.add_constraint({remap(c.polynomial), c.relation, c.line});
    }
    for (std::size_t k = 0; k < pragma_angles_.size(); ++k) {
      const AngleVariable& a = pragma_angles_[k];
      // A variable replaced by its own cosine and sine is gone.
      if (new_index[a.cosine] < 0 || new_index[a.sine] < 0)
        fail_at(pragma_angle_lines_[k],
                "malformed '//@angle' comment: '" + variables_[a.cosine].name + "' or '" +
                    variables_[a.sine].name + "' is itself an angle inside cos/sin");
      system.add_angle({a.name, a.domain, new_index[a.cosine], new_index[a.sine]});
    }
    return system;
  }

  std::vector<Token> tokens_;
  std::string file_;
  MinibexOptions options_;
  std::size_t pos_ = 0;
  mutable int depth_ = 0;  // nesting of parse_unary / parse_power
  std::map<std::string, Interval> constants_;
  std::map<std::string, VariableGroup> groups_;
  std::vector<Variable> variables_;
  std::vector<Constraint> constraints_;
  std::map<int, Angle> angles_;  // by the angle variable's parsed index
  std::set<int> substitutes_;    // parsed indices of cosine and sine variables
  struct NamedSum {
    int variable;            // parsed index of u
    Polynomial sum;          // what u stands for
    std::size_t definition;  // index in constraints_ of u - sum = 0
  };
  std::vector<NamedSum> named_sums_;
  std::vector<AngleVariable> pragma_angles_;
  std::vector<int> pragma_angle_lines_;  // where each of pragma_angles_ was written
};

}  // namespace

PolynomialSystem read_minibex(std::string_view text, const std::string& file,
                              const MinibexOptions& options) {
  PolynomialSystem system = Parser(minibex::tokenize(text, file), file, options).parse();
  return options.defined_variables ? with_defined_variables(system) : system;
}

PolynomialSystem read_minibex_file(const std::string& path, const MinibexOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return read_minibex(buffer.str(), path, options);
}

std::optional<int> expected_solutions_in_file(const std::string& path) {
  std::ifstream in(path);
  static const std::regex pattern(R"(//\s*expected-solutions:\s*([0-9]+))");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, pattern)) return std::stoi(m[1].str());
  return std::nullopt;
}

}  // namespace allgrasp
