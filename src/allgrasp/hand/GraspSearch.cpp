#include "allgrasp/hand/GraspSearch.hpp"

#include <cmath>
#include <memory>

#include "allgrasp/hand/FingerInverseKinematics.hpp"
#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

// The joints as angles for the LP contractor (LinearRelaxationContractor::Options::angles):
// each joint's cosine and sine, original variables (GraspFormulation), over its limits. A
// coupled pair is listed once per joint; the contractor leaves out at most one of the two.
std::vector<AngleVariable> grasp_angles(const HandModel& hand,
                                        const GraspFormulation& formulation) {
  std::vector<AngleVariable> angles;
  for (const auto& v : formulation.fingers) {
    const FingerModel& m = hand.fingers[v.finger];
    for (int i = 0; i < m.joint_count(); ++i) {
      // A joint coupled with a ratio or offset has auxiliary variables: not an LP objective.
      if (formulation.system.variable(v.cosine[i]).role != VariableRole::kOriginal) continue;
      angles.push_back({m.name + " joint " + std::to_string(i + 1),
                        m.paper ? m.paper->limits[i] : m.joints[i].limits, v.cosine[i],
                        v.sine[i]});
    }
  }
  return angles;
}

}  // namespace

SolverOptions grasp_search_options(const HandModel& hand, const Grasp& grasp,
                                   const GraspFormulation& formulation, SolverOptions options) {
  const auto prototype = std::make_shared<const FingerInverseKinematics>(hand, grasp, formulation);
  options.problem_contractor = [prototype]() -> std::unique_ptr<Contractor> {
    return std::make_unique<FingerInverseKinematics>(*prototype);
  };
  // o1, o2 and o0 are the formulation's first nine variables.
  // (Measured on MA-I grasp-points: the same count of boxes as splitting among all originals,
  // 361 against 359; kept because the joints follow from the pose, so its width is what the
  // contractor needs reduced.)
  options.split_first = 9;
  // ... down to a tenth of sigma: the joints move several times as far as the pose (MA-I
  // grasp-4contacts: joints 0.45-0.6 wide in boxes whose pose is 0.06-0.08 wide), so a box
  // whose pose is just under sigma is far from a solution box, and splitting a joint instead
  // leaves the LPs to narrow the pose. MA-I grasp-curve, two threads, one after the other:
  // 46.2 s (205 boxes) against 57.8 s (235); grasp-points the same (23 boxes, 5.9 s).
  // Surfaces a fifth: halving the pose multiplies the boxes along two directions there. Slices
  // of MA-I grasp-4contacts at sigma 0.1 (o1_z in [-0.09, -0.07], o0_x in [-0.09, -0.075]), two
  // threads: 0.2 22.4 and 82.0 s, 0.1 28.7 and 108 s, 0.3 26.1 and 98.8 s, 0.5 27.3 s.
  options.split_first_fraction = formulation.expected_dimension >= 2 ? 0.2 : 0.1;
  // Newton reaches grasp solutions from wide boxes: try Krawczyk on every box.
  options.krawczyk_width = INFINITY;
  options.split_by_smear = true;
  // Curves and surfaces: the widest variable. MA-I grasp-curve, two threads, one after the
  // other: 57.7 s (239 boxes) against 71.9 s (271) by smear.
  if (formulation.expected_dimension > 0) options.split_by_smear = false;
  // MA-I grasp-points, one thread: 299 s against 376 s from the slack basis.
  options.warm_start_relaxation = true;
  // After a box's first LP pass, only the LPs that narrowed their bound by 1% of its width
  // last time. MA-I grasp-points, one thread, two runs side by side each: 0.005 260 s (575
  // boxes, 55 635 LPs), 0.02 255 s (723, 62 532), 0.05 340 s (903, 72 975), all LPs 359 s
  // (359 boxes, 82 190 LPs).
  options.relaxation_productive_fraction = kGraspProductiveFraction;
  // Dantzig's leaving-row rule in the dual simplex (now the default of every search): the same
  // boxes and LPs, in less time where the LPs are degenerate. Two threads, one after the
  // other, against steepest edge: a generic
  // four-contact MA-I surface (sigma 0.1) 28.9 against 38.5 s; a slice of grasp-4contacts (o1_z
  // in [-0.09, -0.07]), one thread, 25.6 and 27.0 s against 37.5 and 36.2 s; grasp-curve 43.5
  // against 46.1 s, and with the cosines' LPs left out (below) 27.4 and 26.5 against 34.2 and
  // 35.2 s; grasp-points 5.7 against 5.7 s.
  options.relaxation_dantzig_pricing = true;
  // Three tangents under each square, not solve's seven: MA-I grasp-points, one thread, 23
  // boxes, 7 864 LPs, 12.4 s against 27 boxes, 7 732 LPs, 14.7 s with five (the grasp's squares
  // are of cosines, sines and unit-vector components, narrow next to the Minibex benchmarks').
  options.relaxation_square_tangents = 3;
  // Shrink again while a pass narrows a variable by a tenth, not solve's 0.03: MA-I
  // grasp-points, two threads, two runs each, alternating: 6.6 and 6.7 s (23 boxes, 7 864 LPs)
  // against 8.7 and 7.8 s (27 boxes, 8 475 LPs); grasp-curve 29.0 and 29.7 s (199 boxes)
  // against 30.3 and 26.8 s (187 boxes), the same within the noise.
  options.min_reduction = kGraspMinReduction;
  // Curves and surfaces: no LPs on a joint's cosine where its sine fixes the angle (or on the
  // sine where the cosine does); propagation bounds it from the other. Two threads, one after
  // the other, against every LP: MA-I grasp-curve 22.9 against 36.2 s (205 boxes both, 32 681
  // against 48 738 LPs; 71 solution boxes against 72), a generic four-contact MA-I surface at
  // sigma 0.1 21.3 against 32.1 s (423 boxes against 405); a slice of grasp-4contacts (o1_z in
  // [-0.09, -0.07]), one thread, 19.4 and 19.1 against 27.2 and 26.7 s. Not for isolated
  // grasps, where the LPs' strength counts: grasp-points 5.6 against 4.8 s (29 boxes against
  // 23). Judged box by box over the box's arc of each joint (the flatter of cosine and sine
  // where both are monotone) rather than once over its limits: two threads, one after the
  // other, grasp-4contacts 243 against 254 s (2 485 boxes, 339 575 LPs against 2 535, 352 990);
  // grasp-curve 199 boxes, 31 450 LPs against 205, 32 700, in 23.2-27.3 s against 23.7-26.2 s
  // (four runs each, alternating: the same within the noise).
  if (formulation.expected_dimension > 0)
    options.relaxation_angles = grasp_angles(hand, formulation);
  // Curves: no LP on a variable already narrower than a tenth of sigma. Two threads, two
  // runs each, alternating: MA-I grasp-curve 13.5 and 14.4 s (207 boxes, 25 344 LPs) against
  // 16.5 and 17.6 s (201, 31 480); a fifth 14.2 s (229 boxes), three tenths 20.7 s (405). Not
  // surfaces: there the narrow variables' LPs tighten the products' facets for the wide ones
  // (a slice of grasp-4contacts, o1_z in [-0.09, -0.07]: 106 solution boxes against 31 at a
  // tenth, 33 at a hundredth, in 11.2 and 8.0 s against 8.4 s).
  if (formulation.expected_dimension == 1) options.relaxation_narrow_enough = 0.1 * options.sigma;
  return options;
}

}  // namespace allgrasp
