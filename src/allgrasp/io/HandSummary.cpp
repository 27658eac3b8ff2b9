#include "allgrasp/io/HandSummary.hpp"

#include <cstdio>
#include <sstream>

namespace allgrasp {

namespace {

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string vector_text(const Eigen::Vector3d& v, double unit) {
  return "[" + number(v.x() / unit) + ", " + number(v.y() / unit) + ", " + number(v.z() / unit) +
         "]";
}

}  // namespace

std::string hand_summary(const HandModel& hand) {
  std::ostringstream out;
  const double length = hand.units.metres_per_length(), angle = hand.units.radians_per_angle();
  out << "hand " << hand.name << " (" << hand.file;
  if (!hand.description.empty()) out << ", description " << hand.description;
  out << "): " << hand.fingers.size() << " finger" << (hand.fingers.size() == 1 ? "" : "s")
      << ", lengths in " << hand.units.length << ", angles in " << hand.units.angle
      << ", zero configuration in the palm frame\n";
  for (const FingerModel& f : hand.fingers) {
    out << "finger " << f.name << ": " << f.joint_count() << " revolute joint"
        << (f.joint_count() == 1 ? "" : "s") << ", "
        << (f.paper ? "the paper's finger (abduction, three parallel flexions)" : "a general chain")
        << "\n";
    for (const FingerJoint& j : f.joints)
      out << "  " << j.name << "  limits [" << number(j.limits.lo() / angle) << ", "
          << number(j.limits.hi() / angle) << "]  axis " << vector_text(j.axis, 1.0) << "  through "
          << vector_text(j.point, length) << "\n";
    out << "  contact point " << vector_text(f.tip_frame * f.tip, length) << "  normal "
        << vector_text(f.tip_frame.linear() * f.tip_normal, 1.0) << "\n";
  }
  if (hand.couplings.empty()) out << "no couplings\n";
  for (const Coupling& c : hand.couplings) {
    out << "coupling " << c.second << " = ";
    if (c.ratio != 1) out << number(c.ratio) << " * ";
    out << c.first;
    if (c.offset != 0) out << " + " << number(c.offset / angle);
    out << "\n";
  }
  return out.str();
}

}  // namespace allgrasp
