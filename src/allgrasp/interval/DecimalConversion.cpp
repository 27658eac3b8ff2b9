#include "allgrasp/interval/DecimalConversion.hpp"

#include <cctype>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "allgrasp/interval/Rounding.hpp"

namespace allgrasp {

namespace {

// Runs `f` under a rounding mode and always restores round-to-nearest. glibc's strtod and
// printf honour the current mode, which gives correctly rounded directed conversions.
template <typename F>
auto with_rounding(int mode, F f) {
  std::fesetround(mode);
  auto result = f();
  std::fesetround(FE_TONEAREST);
  return result;
}

std::optional<double> parse_rounded(const std::string& text, int mode) {
  return with_rounding(mode, [&]() -> std::optional<double> {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) return std::nullopt;
    return value;
  });
}

bool is_plain_decimal(std::string_view t) {
  // digits [. digits] [e [+-] digits], with at least one mantissa digit; no sign, no hex,
  // no inf/nan (the Minibex lexer handles signs as operators).
  std::size_t i = 0, mantissa_digits = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++mantissa_digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == t.size();
}

std::string format_with(double x, int precision, int mode) {
  return with_rounding(mode, [&] {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, x);
    return std::string(buffer);
  });
}

std::string format_shortest(double x, int print_mode, int read_mode) {
  if (std::isinf(x)) return x > 0 ? "oo" : "-oo";
  for (int precision = 1; precision <= 17; ++precision) {
    std::string text = format_with(x, precision, print_mode);
    const bool negative = text[0] == '-';
    const std::string magnitude = negative ? text.substr(1) : text;
    // A negative bound reads as -(magnitude) with the opposite rounding of the magnitude.
    const int magnitude_mode = negative ? (read_mode == FE_DOWNWARD ? FE_UPWARD
                                           : read_mode == FE_UPWARD ? FE_DOWNWARD
                                                                    : read_mode)
                                        : read_mode;
    const auto back = parse_rounded(magnitude, magnitude_mode);
    if (back && (negative ? -*back : *back) == x) return text;
  }
  return format_with(x, 17, print_mode);  // not reached for finite doubles
}

}  // namespace

std::optional<Interval> parse_decimal(std::string_view text) {
  if (!is_plain_decimal(text)) return std::nullopt;
  const std::string s(text);
  const auto lo = parse_rounded(s, FE_DOWNWARD);
  const auto hi = parse_rounded(s, FE_UPWARD);
  if (!lo || !hi) return std::nullopt;
  // A decimal beyond the largest double is a real number all the same: its enclosure is
  // unbounded above.
  return Interval(std::isinf(*lo) ? rounding::kMax : *lo, *hi);
}

std::string format_lower_bound(double x) { return format_shortest(x, FE_UPWARD, FE_DOWNWARD); }
std::string format_upper_bound(double x) { return format_shortest(x, FE_DOWNWARD, FE_UPWARD); }
std::string format_double(double x) { return format_shortest(x, FE_TONEAREST, FE_TONEAREST); }

std::string format_exact(double x) {
  if (std::isinf(x)) return x > 0 ? "oo" : "-oo";
  // glibc prints the exact binary value when asked for enough digits; trim the zeros.
  char buffer[1100];
  std::snprintf(buffer, sizeof buffer, "%.766e", x);
  std::string text(buffer);
  const std::size_t e = text.find('e');
  std::string mantissa = text.substr(0, e), exponent = text.substr(e);
  while (!mantissa.empty() && mantissa.back() == '0') mantissa.pop_back();
  if (!mantissa.empty() && mantissa.back() == '.') mantissa.pop_back();
  return mantissa + exponent;
}

std::pair<std::string, std::string> format_bounds(const Interval& x) {
  std::string lo = format_lower_bound(x.lo()), hi = format_upper_bound(x.hi());
  if (lo == hi) return {lo, hi};
  // Shortest texts sit inside the neighbouring ulps; for a point or two adjacent doubles they
  // may cross. Exact expansions never do. An infinite bound ("oo", which strtod reads as 0)
  // never crosses.
  if (x.is_bounded() &&
      (x.is_point() || std::strtod(lo.c_str(), nullptr) > std::strtod(hi.c_str(), nullptr) ||
       rounding::next_up(x.lo()) >= x.hi())) {
    if (std::isfinite(x.lo())) lo = format_exact(x.lo());
    if (std::isfinite(x.hi())) hi = format_exact(x.hi());
  }
  return {lo, hi};
}

}  // namespace allgrasp
