// How large is a grasp's solution set at a given sigma? Samples it with the local solver
// (LocalGraspSolver, Levenberg-Marquardt from random starts within the joint limits) and counts
// the distinct cells of a sigma grid over the formulation's original variables that the
// accepted configurations fall in, after a quarter of the starts and after all of them (a count
// still growing means the sample has not seen the whole set). A cover at sigma needs boxes of
// that order; this sizes a search before running it, and is a sample, never a proof.
// The first --checks accepted configurations are also projected onto the equations of the
// normal form (Gauss-Newton) and tested for a rank-deficient Jacobian: a solution set that is
// singular there (its equations degenerate to first order, as on MA-I grasp-4contacts, where the
// ring and index fingers mirror each other) is covered by boxes that shrink slowly, and Krawczyk
// cannot prove it a graph.
//
//   solution_set_sample GRASP.yaml [--hand HAND.yaml] [--starts N] [--sigma S] [--seed K]
//                       [--checks N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "allgrasp/hand/LocalGraspSolver.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/solver/EquationProjector.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/NormalForm.hpp"

using namespace allgrasp;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: solution_set_sample GRASP.yaml [--hand HAND.yaml] [--starts N] "
                 "[--sigma S] [--seed K] [--checks N]\n");
    return 2;
  }
  std::string hand_file;
  long starts = 20000;
  double sigma = 0.1;
  unsigned long seed = 1;
  long checks = 200;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--hand"))
      hand_file = argv[i + 1];
    else if (!std::strcmp(argv[i], "--starts"))
      starts = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--sigma"))
      sigma = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed"))
      seed = std::strtoul(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--checks"))
      checks = std::atol(argv[i + 1]);
    else {
      std::fprintf(stderr, "solution_set_sample: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (starts <= 0 || !(sigma > 0) || checks < 0) {
    std::fprintf(stderr,
                 "solution_set_sample: --starts and --sigma must be positive, --checks not "
                 "negative\n");
    return 2;
  }
  try {
    const GraspProblem problem = read_grasp_problem(argv[1], hand_file);
    const Grasp& grasp = problem.grasp;
    const HandModel& hand = problem.hand;
    const GraspFormulation formulation = formulate_grasp(hand, grasp);
    const std::size_t originals = formulation.system.original_count();
    const LocalGraspSolver solver(hand, grasp);
    const NormalForm form = to_normal_form(formulation.system);
    const EquationProjector projector(form.system);
    long checked = 0, singular = 0;
    std::mt19937_64 rng(seed);
    std::set<std::vector<long>> cells;
    std::vector<double> lo(originals, INFINITY), hi(originals, -INFINITY);
    long accepted = 0, cells_at_quarter = 0;
    for (long s = 0; s < starts; ++s) {
      if (s == starts / 4) cells_at_quarter = static_cast<long>(cells.size());
      const auto r = solver.solve(solver.random_start(rng, StartPose::kBestFit));
      if (!r.accepted()) continue;
      ++accepted;
      const std::vector<double> x = configuration_point(formulation, hand, r.configuration);
      std::vector<long> cell(originals);
      for (std::size_t i = 0; i < originals; ++i) {
        cell[i] = static_cast<long>(std::floor(x[i] / sigma));
        lo[i] = std::min(lo[i], x[i]);
        hi[i] = std::max(hi[i], x[i]);
      }
      cells.insert(std::move(cell));
      if (checked < checks) {
        // 60 steps: next to a singular set Gauss-Newton converges only linearly.
        const auto p = projector.project(form.lift(x), 60);
        if (p.residual < 1e-10) {
          ++checked;
          if (!projector.regular(p.point)) ++singular;
        }
      }
    }
    std::printf("%s: expected dimension %d, %ld starts, %ld accepted\n", argv[1],
                formulation.expected_dimension, starts, accepted);
    std::printf(
        "distinct sigma-%g cells of the %zu original variables: %ld after %ld starts, "
        "%zu after %ld\n",
        sigma, originals, cells_at_quarter, starts / 4, cells.size(), starts);
    std::printf(
        "singular points (the equations' Jacobian rank-deficient after projection): %ld of %ld "
        "checked configurations\n",
        singular, checked);
    if (accepted == 0) return 0;
    std::printf("ranges over the sample (lengths in units of the reach, %g m):\n",
                formulation.length_scale);
    for (std::size_t i = 0; i < originals; ++i)
      std::printf("  %-10s [%8.4f, %8.4f]\n",
                  formulation.system.name_of(static_cast<int>(i)).c_str(), lo[i], hi[i]);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
