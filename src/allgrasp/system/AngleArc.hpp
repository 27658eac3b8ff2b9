// Angles through cosine and sine variables, with exact joint limits (design.md section 2).
//
// An angle t in [a, b] becomes c = cos t, s = sin t with c^2 + s^2 = 1. Bounds on c and s alone
// admit angles outside [a, b] once the range is wide; the half-plane cut by the chord from
// (cos a, sin a) to (cos b, sin b), on the side of the arc, makes the set exact for any width.
#pragma once

#include <string>
#include <vector>

#include "allgrasp/interval/Interval.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

// Adds the bounds of c and s and the chord half-plane for t in `domain` (no circle equation).
// The half-plane is computed with outward rounding so that it contains the whole arc.
void add_arc_limits(PolynomialSystem& system, int cosine, int sine, const Interval& domain,
                    int line = 0);

// Adds variables c, s (named `cosine_name`, `sine_name`), c^2 + s^2 = 1 and the arc limits;
// records the angle so that results can report t = atan2(s, c).
AngleVariable add_angle(PolynomialSystem& system, const std::string& name, const Interval& domain,
                        const std::string& cosine_name, const std::string& sine_name, int line = 0);

// The representatives angle + 2k pi that lie in `domain`, as one interval (their hull); empty
// when none does (the domain itself when it spans a million radians or more).
Interval angle_in_domain(const Interval& angle, const Interval& domain);

// An enclosure of { atan2(s, c) + 2k pi : (c, s) in the box } placed in the branch that meets
// `domain` (the angle's range). The whole domain when the box holds the origin.
Interval angle_enclosure(const Interval& cosine, const Interval& sine, const Interval& domain);

// Is sin (cos) one-to-one over the angles of `range`, which then lies within one
// [-pi/2 + k pi, pi/2 + k pi] (within one [k pi, (k + 1) pi])?
bool sine_monotone_over(const Interval& range);
bool cosine_monotone_over(const Interval& range);

// Which of an angle's cosine and sine propagation bounds exactly from the other over the angles
// of `range` (through c^2 + s^2 = 1 and the other's sign there), so that an LP on it adds
// little: the cosine where only the sine is monotone, the sine where only the cosine is, and
// where both are the flatter of the two at the range's middle (the cosine nearer 0 or pi, the
// sine nearer pi/2 or 3 pi/2): there the other one's bounds fix it tightly, while bounding the
// steeper one from the flatter magnifies the flatter one's slack.
enum class RedundantTrigonometry { kNeither, kCosine, kSine };
RedundantTrigonometry redundant_trigonometry(const Interval& range);

// For an angle with cosine and sine at `cosine` and `sine` in `objectives` (one entry per
// original variable, LinearRelaxationContractor::Options::objectives) and its range: clears the
// entry of the one redundant_trigonometry names. False when it names neither, or when one of
// the two is cleared already (a pair listed twice, as coupled joints are): nothing cleared.
bool leave_out_redundant_trigonometry(std::vector<char>& objectives, std::size_t cosine,
                                      std::size_t sine, const Interval& range);

// The cosine-sine pairs of `system` for LinearRelaxationContractor::Options::angles: its angles,
// and every pair of original variables (x, y) that an equation x^2 + y^2 = 1 (times any
// nonzero factor) puts on the unit circle, as an angle atan2(y, x) of any range, when neither
// is a cosine or sine already nor in an earlier pair. (Inverse kinematics written with explicit
// cosines and sines, as kin1 is, then leaves out LPs as its angle form does.)
std::vector<AngleVariable> trigonometric_pairs(const PolynomialSystem& system);

}  // namespace allgrasp
