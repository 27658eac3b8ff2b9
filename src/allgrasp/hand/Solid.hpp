// A simple solid for collision tests (issue 29): a sphere, a capsule (the points within a radius
// of a segment) or a box with edges along its frame's axes, in the frame of the body it belongs
// to (palm frame for the palm, object frame for the object), in metres.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace allgrasp {

struct Solid {
  enum class Shape { kSphere, kCapsule, kBox };
  Shape shape = Shape::kSphere;
  // Sphere: centre and radius. Capsule: the segment from -> to and the radius. Box: centre and
  // half the edge lengths.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
  double radius = 0;
};

std::string to_string(Solid::Shape shape);

}  // namespace allgrasp
