// Collision classification of one configuration (issue 29): FCL's distance query (Pan,
// Chitta, Manocha, "FCL: A general purpose library for collision and proximity queries", ICRA
// 2012) over every tested pair of the scene's solids.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "allgrasp/hand/CollisionScene.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"

namespace allgrasp {

enum class CollisionClass { kFree, kColliding, kUnknown };
std::string to_string(CollisionClass c);

// A configuration is free when every tested pair is farther apart than this (metres), colliding
// when one overlaps deeper; within it of touching it is unknown (too close to call in floating
// point).
inline constexpr double kCollisionTolerance = 1e-9;

struct CollisionVerdict {
  CollisionClass kind = CollisionClass::kFree;
  // The pair with the smallest signed distance (metres; negative: the overlap's depth), the
  // solids' names; none (infinite distance) when the scene has no pair.
  std::string first, second;
  double distance = std::numeric_limits<double>::infinity();
};

// Each tested pair's signed distance at a configuration (the scene's pairs, in order).
std::vector<double> pair_distances(const CollisionScene& scene,
                                   const HandConfiguration& configuration);

CollisionVerdict classify_configuration(const CollisionScene& scene,
                                        const HandConfiguration& configuration);

}  // namespace allgrasp
