// Exact conversions between decimal text and intervals, so that a constant written in a file
// (0.1, pi, 1e-320) is enclosed rigorously and a written interval reads back to itself.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "allgrasp/interval/Interval.hpp"

namespace allgrasp {

// The tightest interval of doubles around the decimal number in `text` (a point when the
// decimal is a double). std::nullopt when `text` is not a whole decimal number.
std::optional<Interval> parse_decimal(std::string_view text);

// The shortest decimal d with round_down(d) == x (for a lower bound) or round_up(d) == x
// (for an upper bound), so that parse_decimal of the text returns x on that side.
std::string format_lower_bound(double x);
std::string format_upper_bound(double x);
// Shortest decimal that reads back to x under round-to-nearest (for display).
std::string format_double(double x);

}  // namespace allgrasp
