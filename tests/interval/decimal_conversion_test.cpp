// Decimal text <-> intervals against MPFR's correctly rounded conversions: parsing gives the
// tightest enclosure, and the formatted bounds are the shortest decimals that read back to the
// same double on their side.
#include <gtest/gtest.h>

#include <cctype>
#include <cfenv>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include "allgrasp/interval/DecimalConversion.hpp"
#include "test_support.hpp"

namespace allgrasp::test {
namespace {

// The roundings of the decimal number written in `text` (sign allowed), by MPFR.
Rounded decimal_value(const std::string& text) {
  Real lo(Precision{53}), hi(Precision{53});
  EXPECT_EQ(mpfr_set_str(lo.get(), text.c_str(), 10, MPFR_RNDD), 0) << text;
  mpfr_set_str(hi.get(), text.c_str(), 10, MPFR_RNDU);
  return {lo.down(), hi.up()};
}

// Significant digits of a %g-style text: digits of the mantissa without leading or trailing
// zeros (at least 1).
int significant_digits(const std::string& text) {
  std::string digits;
  for (char c : text) {
    if (c == 'e' || c == 'E') break;
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  }
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  const auto last = digits.find_last_not_of('0');
  return static_cast<int>(last - first + 1);
}

// The nearest decimal with `digits` significant digits on the `mode` side of x, by MPFR.
std::string decimal_toward(double x, int digits, mpfr_rnd_t mode) {
  const Real value(x);
  mpfr_exp_t exponent = 0;
  char* text = mpfr_get_str(nullptr, &exponent, 10, digits, value.get(), mode);
  std::string s(text);
  mpfr_free_str(text);
  const bool negative = s[0] == '-';
  if (negative) s = s.substr(1);
  return (negative ? "-0." : "0.") + s + "e" + std::to_string(exponent);
}

// parse_decimal of a possibly negative text: the magnitude is parsed and the interval negated.
std::optional<Interval> parse_signed(const std::string& text) {
  if (!text.empty() && text[0] == '-') {
    const auto magnitude = parse_decimal(text.substr(1));
    if (!magnitude) return std::nullopt;
    return -*magnitude;
  }
  return parse_decimal(text);
}

double round_down(const char* decimal) { return decimal_value(decimal).down; }
double round_up(const char* decimal) { return decimal_value(decimal).up; }

TEST(ParseDecimal, OneTenthIsAOneUlpEnclosure) {
  const auto x = parse_decimal("0.1");
  ASSERT_TRUE(x);
  EXPECT_LT(x->lo(), x->hi());
  EXPECT_EQ(x->hi(), next_up(x->lo()));
  EXPECT_EQ(x->lo(), round_down("0.1"));
  EXPECT_EQ(x->hi(), round_up("0.1"));
  // Exactly: 10 lo < 1 < 10 hi (the products are exact at 2200 bits).
  const Real lo(x->lo()), hi(x->hi());
  Real ten_lo, ten_hi;
  mpfr_mul_ui(ten_lo.get(), lo.get(), 10, MPFR_RNDN);
  mpfr_mul_ui(ten_hi.get(), hi.get(), 10, MPFR_RNDN);
  EXPECT_LT(mpfr_cmp_ui(ten_lo.get(), 1), 0);
  EXPECT_GT(mpfr_cmp_ui(ten_hi.get(), 1), 0);
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);  // the rounding mode is restored
}

TEST(ParseDecimal, DoublesArePoints) {
  EXPECT_EQ(parse_decimal("0.5"), Interval(0.5));
  EXPECT_EQ(parse_decimal("2"), Interval(2.0));
  EXPECT_EQ(parse_decimal("0"), Interval(0.0));
  EXPECT_EQ(parse_decimal("000.000"), Interval(0.0));
  EXPECT_EQ(parse_decimal("1e22"), Interval(1e22));  // 10^22 is a double
  EXPECT_EQ(parse_decimal("0.125"), Interval(0.125));
  EXPECT_EQ(parse_decimal("1.5E+3"), Interval(1500.0));
  EXPECT_EQ(parse_decimal("25e-2"), Interval(0.25));
  EXPECT_EQ(parse_decimal("1."), Interval(1.0));
  EXPECT_EQ(parse_decimal(".5"), Interval(0.5));
  EXPECT_EQ(parse_decimal("9007199254740992"), Interval(0x1p53));
  EXPECT_EQ(parse_decimal("9007199254740993"), Interval(0x1p53, 0x1p53 + 2));  // 2^53 + 1
  const auto third = parse_decimal("1e23");                                    // not a double
  ASSERT_TRUE(third);
  EXPECT_EQ(third->hi(), next_up(third->lo()));
}

TEST(ParseDecimal, BeyondTheDoubleRange) {
  EXPECT_EQ(parse_decimal("1e400"), Interval(kMax, kInf));
  EXPECT_EQ(parse_decimal("1e-400"), Interval(0.0, kDenormMin));
  EXPECT_EQ(parse_decimal("2e-324"), Interval(0.0, kDenormMin));
  EXPECT_EQ(parse_decimal("1.7976931348623159e308"), Interval(kMax, kInf));
  EXPECT_EQ(parse_decimal("1.7976931348623157e308"), Interval(next_down(kMax), kMax));
  EXPECT_EQ(parse_decimal("5e-324"), Interval(kDenormMin, 2 * kDenormMin));
  EXPECT_EQ(parse_decimal("4.9406564584124654e-324"), Interval(0.0, kDenormMin));
  EXPECT_EQ(parse_decimal("2.2250738585072014e-308"), Interval(kMinNormal, next_up(kMinNormal)));
}

TEST(ParseDecimal, RejectsMalformedText) {
  for (const char* bad : {"",    "1e",   ".",   "abc",   "1.2.3", "-1",    "+1",      " 1",
                          "1 ",  "0x10", "inf", "nan",   "1e+",   "e5",    "1,5",     "1e5.5",
                          ".e1", "1..",  "--1", "1e--1", "1d",    "0x1p3", "infinity"}) {
    EXPECT_FALSE(parse_decimal(bad)) << '"' << bad << '"';
  }
  EXPECT_FALSE(
      parse_decimal(std::string_view("1\0"
                                     "2",
                                     3)));  // embedded NUL
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

TEST(ParseDecimal, RandomDecimalsGiveTheTightestEnclosure) {
  Sampler sampler(1001);
  Failures failures;
  for (int i = 0; i < 20000; ++i) {
    std::string text;
    const int digits = 1 + sampler.below(sampler.chance(0.2) ? 60 : 20);
    const int point = sampler.below(digits + 2) - 1;  // -1: no point
    for (int d = 0; d < digits; ++d) {
      if (d == point) text += '.';
      text += static_cast<char>('0' + sampler.below(10));
    }
    if (point == digits) text += '.';
    if (sampler.chance(0.8)) {
      text += sampler.chance(0.5) ? 'e' : 'E';
      const int range = sampler.chance(0.3) ? 800 : 40;
      const int exponent = sampler.below(2 * range + 1) - range;
      text += (exponent < 0          ? "-"
               : sampler.chance(0.3) ? "+"
                                     : "") +
              std::to_string(std::abs(exponent));
    }
    const auto parsed = parse_decimal(text);
    const Rounded e = decimal_value(text);
    const Interval expected = Interval(e.down, e.up);
    failures.check(parsed && *parsed == expected, [&] {
      return text + " -> " + (parsed ? hex(*parsed) : "nullopt") + ", expected " + hex(expected);
    });
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
}

TEST(FormatBounds, KnownShortestTexts) {
  EXPECT_EQ(format_lower_bound(round_down("0.1")), "0.1");
  EXPECT_EQ(format_upper_bound(round_up("0.1")), "0.1");
  EXPECT_EQ(format_lower_bound(round_up("0.1")), "0.10000000000000001");
  EXPECT_EQ(format_upper_bound(round_down("0.1")), "0.09999999999999999");
  EXPECT_EQ(format_lower_bound(-round_up("0.1")), "-0.1");
  EXPECT_EQ(format_upper_bound(-round_down("0.1")), "-0.1");
  EXPECT_EQ(format_lower_bound(1.0), "1");
  EXPECT_EQ(format_upper_bound(0.5), "0.5");
  EXPECT_EQ(format_lower_bound(0.0), "0");
  EXPECT_EQ(format_lower_bound(kInf), "oo");
  EXPECT_EQ(format_upper_bound(-kInf), "-oo");
  EXPECT_EQ(format_lower_bound(kDenormMin), "5e-324");
  EXPECT_EQ(format_upper_bound(kMax), "1.7976931348623157e+308");
  EXPECT_EQ(format_lower_bound(kMax), "2e+308");  // round_down(2e308) is DBL_MAX
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

TEST(FormatBounds, RandomDoublesRoundTripAndAreShortest) {
  Sampler sampler(1002);
  Failures failures;
  for (int i = 0; i < 20000; ++i) {
    const double x = sampler.any();
    const std::string lower = format_lower_bound(x), upper = format_upper_bound(x);
    // parse_decimal returns x on the bound's side (negative texts: negated magnitude).
    const auto lo = parse_signed(lower), hi = parse_signed(upper);
    failures.check(lo && lo->lo() == x, [&] { return hex(x) + " lower text " + lower; });
    failures.check(hi && hi->hi() == x, [&] { return hex(x) + " upper text " + upper; });
    // The same, independently of glibc: round_down(lower) == x == round_up(upper).
    failures.check(decimal_value(lower).down == x, [&] { return hex(x) + " lower " + lower; });
    failures.check(decimal_value(upper).up == x, [&] { return hex(x) + " upper " + upper; });
    // Shortest: no decimal with one digit less works (the nearest one on the right side is
    // the only candidate).
    const int lower_digits = significant_digits(lower), upper_digits = significant_digits(upper);
    if (lower_digits > 1) {
      const std::string shorter = decimal_toward(x, lower_digits - 1, MPFR_RNDU);
      failures.check(decimal_value(shorter).down != x,
                     [&] { return hex(x) + " lower " + lower + " but " + shorter + " works"; });
    }
    if (upper_digits > 1) {
      const std::string shorter = decimal_toward(x, upper_digits - 1, MPFR_RNDD);
      failures.check(decimal_value(shorter).up != x,
                     [&] { return hex(x) + " upper " + upper + " but " + shorter + " works"; });
    }
    // Display form: round to nearest back to x.
    const std::string shown = format_double(x);
    failures.check(std::strtod(shown.c_str(), nullptr) == x,
                   [&] { return hex(x) + " shown as " + shown; });
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

TEST(FormatBounds, WrittenIntervalsReadBackToThemselves) {
  Sampler sampler(1003);
  for (int i = 0; i < 5000; ++i) {
    const Interval x = sampler.bounded();
    const auto lo = parse_signed(format_lower_bound(x.lo()));
    const auto hi = parse_signed(format_upper_bound(x.hi()));
    ASSERT_TRUE(lo && hi);
    ASSERT_EQ(Interval(lo->lo(), hi->hi()), x) << hex(x);
  }
}

// The exact comparison of two decimal texts (at 4000 bits, distinct decimals of up to 767
// digits within the double range cannot round to the same value).
int compare_decimals(const std::string& a, const std::string& b) {
  Real x(Precision{4000}), y(Precision{4000});
  EXPECT_EQ(mpfr_set_str(x.get(), a.c_str(), 10, MPFR_RNDN), 0) << a;
  EXPECT_EQ(mpfr_set_str(y.get(), b.c_str(), 10, MPFR_RNDN), 0) << b;
  return mpfr_cmp(x.get(), y.get());
}

TEST(FormatExact, IsTheExactDecimalValue) {
  Sampler sampler(1004);
  Failures failures;
  for (int i = 0; i < 5000; ++i) {
    const double x = i == 0 ? next_down(kMinNormal) : i == 1 ? -kMax : sampler.any();
    const std::string text = format_exact(x);
    // Exact: the decimal converts to a 53-bit binary number without rounding, and it is x.
    Real value(Precision{53});
    const int inexact = mpfr_strtofr(value.get(), text.c_str(), nullptr, 10, MPFR_RNDN);
    failures.check(inexact == 0 && mpfr_cmp_d(value.get(), x) == 0,
                   [&] { return hex(x) + " -> " + text; });
    const std::string mantissa = text.substr(0, text.find('e'));
    failures.check(mantissa.back() != '0' || mantissa == "0" || mantissa == "-0",
                   [&] { return hex(x) + " -> " + text + " has trailing zeros"; });
    failures.check(significant_digits(text) <= 767, [&] { return hex(x) + " -> " + text; });
    const auto back = parse_signed(text);
    failures.check(back && *back == Interval(x), [&] { return hex(x) + " -> " + text; });
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  EXPECT_EQ(format_exact(1.0), "1e+00");
  EXPECT_EQ(format_exact(-0.375), "-3.75e-01");
  EXPECT_EQ(format_exact(0.1), "1.000000000000000055511151231257827021181583404541015625e-01");
  EXPECT_EQ(format_exact(kInf), "oo");
  EXPECT_EQ(format_exact(-kInf), "-oo");
}

TEST(FormatBounds, IntervalTextsReadBackAndNeverCross) {
  Sampler sampler(1005);
  Failures failures;
  for (int i = 0; i < 5000; ++i) {
    const Interval x = sampler.interval();
    const auto [lo, hi] = format_bounds(x);
    const std::string what = hex(x) + " -> " + lo + ", " + hi;
    if (x.lo() == -kInf) {
      failures.check(lo == "-oo", [&] { return what; });
    } else {
      const auto back = parse_signed(lo);
      failures.check(back && back->lo() == x.lo(), [&] { return what + " (lower)"; });
    }
    if (x.hi() == kInf) {
      failures.check(hi == "oo", [&] { return what; });
    } else {
      const auto back = parse_signed(hi);
      failures.check(back && back->hi() == x.hi(), [&] { return what + " (upper)"; });
    }
    if (x.is_bounded()) {
      failures.check(lo == hi || compare_decimals(lo, hi) <= 0, [&] { return what + " cross"; });
    }
    // Shortest texts unless x is a point or two adjacent doubles, whose shortest texts may
    // cross (half-lines included: "oo" never crosses).
    if (!x.is_point() && next_up(x.lo()) < x.hi()) {
      failures.check(lo == format_lower_bound(x.lo()) && hi == format_upper_bound(x.hi()),
                     [&] { return what + " not the shortest texts"; });
    }
  }
  EXPECT_EQ(failures.count(), 0) << failures.report();
  // One decimal encloses parse_decimal(d): both texts are d.
  EXPECT_EQ(format_bounds(*parse_decimal("0.1")),
            std::make_pair(std::string("0.1"), std::string("0.1")));
  for (int i = 0; i < 2000; ++i) {
    // Up to 15 significant digits, within the normal range: the only such decimal in the
    // one-ulp windows around it.
    std::string d = std::to_string(1 + sampler.below(9)) + ".";
    const int digits = sampler.below(15);
    for (int k = 0; k < digits; ++k) d += static_cast<char>('0' + sampler.below(10));
    d += "e" + std::to_string(sampler.below(600) - 300);
    const auto x = parse_decimal(d);
    ASSERT_TRUE(x);
    const auto [lo, hi] = format_bounds(*x);
    ASSERT_EQ(lo, hi) << d;
    ASSERT_EQ(compare_decimals(lo, d), 0) << d << " -> " << lo;
  }
  // A point whose shortest texts differ: exact expansions, which cannot cross.
  const double a = round_down("0.1");
  const auto [plo, phi] = format_bounds(Interval(a));
  EXPECT_EQ(plo, phi);
  EXPECT_EQ(plo, format_exact(a));
  EXPECT_EQ(format_bounds(Interval(0.1, kInf)),
            std::make_pair(std::string("0.10000000000000001"), std::string("oo")));
  EXPECT_EQ(format_bounds(Interval(-kInf, -5.0)),
            std::make_pair(std::string("-oo"), std::string("-5")));
}

}  // namespace
}  // namespace allgrasp::test
