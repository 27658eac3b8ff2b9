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
                        m.paper ? m.paper->limits[i] : m.joints[i].limits, v.cosine[i], v.sine[i]});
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
  // The object pose first: o1, o2 and o0 are the formulation's first nine variables, and the
  // joints follow from them, so the pose's width is what the contractor needs reduced.
  // Measurements behind this and every setting below: docs/benchmarks.md, "Grasp settings".
  options.split_first = 9;
  // ... down to a tenth of sigma: the joints move several times as far as the pose, so a box
  // whose pose is just under sigma is far from a solution box, and splitting a joint instead
  // leaves the LPs to narrow the pose. Surfaces a fifth: halving the pose multiplies the boxes
  // along two directions there.
  options.split_first_fraction = formulation.expected_dimension >= 2 ? 0.2 : 0.1;
  // Newton reaches grasp solutions from wide boxes: try Krawczyk on every box.
  options.krawczyk_width = INFINITY;
  // Isolated grasps split by smear, which closes boxes faster than splitting the widest.
  options.split_by_smear = true;
  // Curves and surfaces: the widest variable, which covers them in fewer boxes than smear.
  if (formulation.expected_dimension > 0) options.split_by_smear = false;
  // Consecutive relaxations of a grasp share nearly all their rows: start from the last basis.
  options.warm_start_relaxation = true;
  // After a box's first LP pass, only the LPs that narrowed their bound by 1% of its width
  // last time.
  options.relaxation_productive_fraction = kGraspProductiveFraction;
  // Dantzig's leaving-row rule in the dual simplex (now the default of every search): the same
  // boxes and LPs, in less time where the LPs are large and degenerate (surfaces).
  options.relaxation_dantzig_pricing = true;
  // Three tangents under each square, not solve's seven: the grasp's squares are of cosines,
  // sines and unit-vector components, narrow next to the Minibex benchmarks'.
  options.relaxation_square_tangents = 3;
  // Shrink again while a pass narrows a variable by a tenth, not solve's 0.03: more passes
  // cost grasps more than they save.
  options.min_reduction = kGraspMinReduction;
  // Curves and surfaces: no LPs on a joint's cosine where its sine fixes the angle over the
  // box's arc (or on the sine where the cosine does); propagation bounds it from the other.
  // Not for isolated grasps, where the LPs' strength counts.
  if (formulation.expected_dimension > 0)
    options.relaxation_angles = grasp_angles(hand, formulation);
  // Curves: no LP on a variable already narrower than a tenth of sigma, which a cover of boxes
  // sigma wide does not need. Not surfaces: there the narrow variables' LPs tighten the
  // products' facets for the wide ones.
  if (formulation.expected_dimension == 1) options.relaxation_narrow_enough = 0.1 * options.sigma;
  return options;
}

}  // namespace allgrasp
