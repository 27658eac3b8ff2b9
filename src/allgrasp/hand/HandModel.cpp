#include "allgrasp/hand/HandModel.hpp"

#include <cmath>

namespace allgrasp {

double Units::radians_per_angle() const { return angle == "deg" ? M_PI / 180.0 : 1.0; }

int HandModel::find(const std::string& finger) const {
  for (std::size_t i = 0; i < fingers.size(); ++i)
    if (fingers[i].name == finger) return static_cast<int>(i);
  return -1;
}

double HandModel::reach() const {
  double r = 0;
  for (const auto& f : fingers)
    r = std::max(r, f.base.norm() + f.proximal + f.middle + f.tip.norm());
  return r;
}

}  // namespace allgrasp
