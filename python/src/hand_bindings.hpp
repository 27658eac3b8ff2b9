// The Python classes Hand and Grasp and the functions over them (load_hand, load_grasp,
// forward_kinematics). Every use of the hand model's fingers, joints and couplings in the
// module is in hand_bindings.cpp, so that a change of the hand model changes that file only.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "allgrasp/hand/HandModel.hpp"

namespace allgrasp::python {

// A hand as Python holds it: the model is shared by the grasps made on it.
struct PythonHand {
  std::shared_ptr<const HandModel> model;
};

// A grasp checked against its hand.
struct PythonGrasp {
  std::shared_ptr<const HandModel> hand;
  Grasp grasp;
};

void bind_hand(pybind11::module_& module);

}  // namespace allgrasp::python
