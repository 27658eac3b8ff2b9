// Configurations spread over a grasp's solution set (issue 26): farthest-point sampling over the
// solution boxes of the cover (Gonzalez 1985: each next box the one farthest from those taken,
// by the original variables' midpoints), each box's midpoint projected onto the equations
// (minimum-norm Gauss-Newton, residual <= 1e-9) and kept only within every inequality (the
// joint limits) and apart from the configurations kept already.
#pragma once

#include <cstddef>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

struct SampledConfiguration {
  std::vector<double> point;  // over the system's variables
  double residual = 0;        // largest |equation| at point
  int solution = -1;          // the solution box it was projected from
};

// Up to `count` configurations from `boxes` (over `system`'s variables, the first
// `original_count` of which judge distance); fewer when the boxes give fewer distinct ones.
std::vector<SampledConfiguration> sample_configurations(const PolynomialSystem& system,
                                                        std::size_t original_count,
                                                        const std::vector<Box>& boxes,
                                                        std::size_t count);

}  // namespace allgrasp
