#include "allgrasp/hand/Solid.hpp"

namespace allgrasp {

std::string to_string(Solid::Shape shape) {
  switch (shape) {
    case Solid::Shape::kSphere:
      return "sphere";
    case Solid::Shape::kCapsule:
      return "capsule";
    case Solid::Shape::kBox:
      return "box";
  }
  return "?";
}

}  // namespace allgrasp
