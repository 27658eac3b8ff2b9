// Collision classification of a whole box of configurations (issue 29), rigorously: interval
// forward kinematics of every solid over the box's joint cosines and sines and object pose
// (the product of exponentials, Rodrigues' formula in interval arithmetic, outward rounding),
// then for each tested pair a lower bound on the distance between the solids' axes or boxes
// (free when it clears the radii for every pair) and an upper bound through fixed points of
// both (colliding when one pair overlaps wherever the box's configurations put it).
//
// The bounds hold for every joint angle whose cosine and sine lie in the box and every object
// pose whose axes o1, o2 and origin lie in it (o3 = o1 x o2), solutions of the grasp or not
// (a joint coupled with an offset or ratio -1 takes its own variables' intervals, which enclose
// it at every solution in the box).
#pragma once

#include "allgrasp/hand/CollisionQuery.hpp"
#include "allgrasp/hand/CollisionScene.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

// kFree: no configuration in the box collides; kColliding: every configuration in it does;
// kUnknown otherwise (or not proven either way). `box` is over the formulation's variables
// (a solution box, or a search box of the lifted system, which keeps their indices).
CollisionClass classify_box(const CollisionScene& scene, const GraspFormulation& formulation,
                            const Box& box);

}  // namespace allgrasp
