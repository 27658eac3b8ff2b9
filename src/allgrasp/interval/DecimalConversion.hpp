// Exact conversions between decimal text and intervals, so that a constant written in a file
// (0.1, pi, 1e-320) is enclosed rigorously and a written interval reads back to itself.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "allgrasp/interval/Interval.hpp"

namespace allgrasp {

// The tightest interval of doubles around the decimal number in `text` (a point when the
// decimal is a double). std::nullopt when `text` is not a whole decimal number.
std::optional<Interval> parse_decimal(std::string_view text);

// The shortest decimal d with round_down(d) == x (for a lower bound) or round_up(d) == x
// (for an upper bound), so that parse_decimal of the text returns x on that side.
std::string format_lower_bound(double x);
std::string format_upper_bound(double x);
// The exact decimal value of a finite double (up to 767 significant digits), "oo"/"-oo" for
// infinities.
std::string format_exact(double x);
// Text for the bounds of x, lower first, such that parse_decimal gives back x's bounds on
// their sides and the lower text is never above the upper one as a decimal (so that any
// reader, IBEX included, sees a non-empty interval). Shortest decimals where that allows,
// exact expansions otherwise. Both texts are equal when one decimal encloses x exactly.
std::pair<std::string, std::string> format_bounds(const Interval& x);
// Shortest decimal that reads back to x under round-to-nearest (for display).
std::string format_double(double x);

}  // namespace allgrasp
