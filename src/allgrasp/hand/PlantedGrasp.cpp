#include "allgrasp/hand/PlantedGrasp.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace allgrasp {

namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  // Gaussian components give a direction uniform on the sphere.
  std::normal_distribution<double> normal;
  Eigen::Vector3d v(normal(rng), normal(rng), normal(rng));
  return v.normalized();
}

// Uniform on the sphere by rejection from the cube (not random_unit: the tests' random hands
// keep their streams).
Eigen::Vector3d random_direction(std::mt19937_64& rng) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  } while (v.norm() < 0.2 || v.norm() > 1);
  return v.normalized();
}

std::string number(double x) { return round_trip_text(x); }
std::string vector_text(const Eigen::Vector3d& v) { return round_trip_text(v); }

std::string couplings_text(const std::vector<Coupling>& couplings) {
  std::string text = "couplings:\n";
  for (const Coupling& k : couplings) {
    text += "  - {joints: [\"" + k.first + "\", \"" + k.second + "\"]";
    if (k.ratio != 1) text += ", ratio: " + number(k.ratio);
    if (k.offset != 0) text += ", offset: " + number(k.offset);
    text += "}\n";
  }
  return couplings.empty() ? "" : text;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

std::string round_trip_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string round_trip_text(const Eigen::Vector3d& v) {
  return "[" + round_trip_text(v[0]) + ", " + round_trip_text(v[1]) + ", " + round_trip_text(v[2]) +
         "]";
}

HandModel random_ma1_like_hand(std::mt19937_64& rng, int finger_count) {
  if (finger_count < 1 || finger_count > 5)
    throw std::invalid_argument("random_ma1_like_hand: 1 to 5 fingers");
  HandModel hand;
  hand.name = "random-ma1-like";
  const char* names[] = {"ring", "middle", "index", "thumb", "little"};
  // The little finger beside the ring finger; the first four are drawn first, as always, so
  // that a seed gives the same four-finger hand whatever the count.
  for (int j = 0; j < finger_count; ++j) {
    PaperFinger f;
    const double across = j < 4 ? -0.067 + 0.067 * j : -0.134;
    f.base = Eigen::Vector3d(0.01, across, 0.2) + 0.01 * random_unit(rng);
    f.abduction_axis = random_unit(rng);
    f.zero_flexion_axis = Eigen::AngleAxisd(uniform(rng, -M_PI, M_PI), f.abduction_axis) *
                          f.abduction_axis.unitOrthogonal();
    f.proximal = uniform(rng, 0.05, 0.08);
    f.middle = uniform(rng, 0.04, 0.06);
    f.tip = Eigen::Vector3d(0, uniform(rng, 0.02, 0.03), uniform(rng, 0.01, 0.02));
    f.tip_normal =
        Eigen::Vector3d(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), 1).normalized();
    f.limits = {Interval(-0.3, 0.3), Interval(-1.6, 0.0), Interval(0.0, 1.6), Interval(0.0, 1.6)};
    if (j == 3) f.limits[1] = Interval(1.5, 4.7);
    hand.fingers.push_back(paper_finger_model(names[j], f));
  }
  return hand;
}

Grasp grasp_of_configuration(const HandModel& hand, const HandConfiguration& configuration,
                             int finger_count) {
  Grasp grasp;
  const Eigen::Matrix3d rotation = configuration.object_pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d origin = configuration.object_pose.topRightCorner<3, 1>();
  for (int j = 0; j < finger_count; ++j) {
    const FingerModel& m = hand.fingers[j];
    const FingertipContact tip = finger_contact(m, configuration.joints[j]);
    grasp.contacts.push_back({m.name, rotation.transpose() * (tip.point - origin),
                              -(rotation.transpose() * tip.normal).normalized()});
  }
  return grasp;
}

const std::vector<std::vector<int>>& general_finger_structures() {
  static const std::vector<std::vector<int>> structures = {{1, 1, 2}, {1, 3},       {1, 1, 1, 1},
                                                           {2, 1},    {1, 1, 1, 2}, {1, 2}};
  return structures;
}

FingerModel random_general_finger(std::mt19937_64& rng, const std::string& name,
                                  const std::vector<int>& runs, const Eigen::Vector3d& base) {
  FingerModel f;
  f.name = name;
  Eigen::Vector3d point = base;
  int index = 0;
  for (int length : runs) {
    const Eigen::Vector3d axis = random_direction(rng);
    for (int k = 0; k < length; ++k) {
      FingerJoint joint;
      joint.name = name + "_j" + std::to_string(++index);
      joint.point = point;
      joint.axis = k > 0 && uniform(rng, 0, 1) < 0.3 ? -axis : axis;
      const double width = uniform(rng, 0.4, uniform(rng, 0, 1) < 0.2 ? 4.0 : 2.0);
      const double lo = uniform(rng, -1.5, 1.5 - width / 2);
      joint.limits = Interval(lo, lo + width);
      f.joints.push_back(joint);
      point += uniform(rng, 0.01, 0.05) * random_direction(rng);
    }
  }
  f.tip_frame = Eigen::Isometry3d::Identity();
  f.tip_frame.linear() =
      Eigen::AngleAxisd(uniform(rng, -M_PI, M_PI), random_direction(rng)).toRotationMatrix();
  f.tip_frame.translation() = point;
  f.tip = uniform(rng, 0.005, 0.02) * random_direction(rng);
  f.tip_normal = random_direction(rng);
  return f;
}

HandModel random_general_hand(std::mt19937_64& rng, int fingers, int structure) {
  const auto& structures = general_finger_structures();
  HandModel hand;
  hand.name = "random";
  for (int j = 0; j < fingers; ++j) {
    const auto& runs = structures[static_cast<std::size_t>(structure + j) % structures.size()];
    hand.fingers.push_back(random_general_finger(rng, "f" + std::to_string(j), runs,
                                                 Eigen::Vector3d(0, 0.03 * j, 0.02 * (j % 2))));
  }
  return hand;
}

PlantedGrasp plant_grasp(const HandModel& hand, std::mt19937_64& rng, int finger_count,
                         const std::vector<Coupling>& couplings, double at_limit) {
  PlantedGrasp p;
  p.hand = hand;
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(uniform(rng, -M_PI, M_PI), random_unit(rng)).toRotationMatrix();
  const Eigen::Vector3d origin(uniform(rng, 0.05, 0.1), uniform(rng, -0.02, 0.02),
                               uniform(rng, 0.15, 0.25));
  p.configuration.object_pose.topLeftCorner<3, 3>() = rotation;
  p.configuration.object_pose.topRightCorner<3, 1>() = origin;
  for (int j = 0; j < finger_count; ++j) {
    const FingerModel& m = hand.fingers[j];
    std::vector<double> theta;
    for (const FingerJoint& joint : m.joints) {
      theta.push_back(uniform(rng, joint.limits.lo(), joint.limits.hi()));
      if (at_limit > 0 && uniform(rng, 0, 1) < at_limit)
        theta.back() = uniform(rng, 0, 1) < 0.5 ? joint.limits.lo() : joint.limits.hi();
    }
    p.configuration.joints.push_back(theta);
  }
  // A coupled joint follows its partner (in the order given; the callers' couplings keep
  // it within its limits).
  for (const Coupling& k : couplings) {
    const JointIndex a = hand.find_joint(k.first), b = hand.find_joint(k.second);
    if (!a.found() || !b.found() || a.finger >= finger_count || b.finger >= finger_count)
      throw std::invalid_argument("plant_grasp: coupling " + k.first + " -> " + k.second +
                                  " is not between the grasp's joints");
    p.configuration.joints[b.finger][b.joint] =
        k.ratio * p.configuration.joints[a.finger][a.joint] + k.offset;
  }
  p.grasp = grasp_of_configuration(hand, p.configuration, finger_count);
  p.grasp.couplings = couplings;
  return p;
}

void write_hand_yaml(const HandModel& hand, const std::string& path) {
  std::string text = "name: " + hand.name + "\nfingers:\n";
  for (const FingerModel& finger : hand.fingers) {
    if (!finger.paper)
      throw std::invalid_argument("write_hand_yaml: finger '" + finger.name +
                                  "' is not the paper's finger");
    const PaperFinger& f = *finger.paper;
    text += "  - name: " + finger.name + "\n";
    text += "    base: " + vector_text(f.base) + "\n";
    text += "    abduction_axis: " + vector_text(f.abduction_axis) + "\n";
    text += "    zero_flexion_axis: " + vector_text(f.zero_flexion_axis) + "\n";
    text += "    phalanges: [" + number(f.proximal) + ", " + number(f.middle) + "]\n";
    text += "    tip: " + vector_text(f.tip) + "\n";
    text += "    tip_normal: " + vector_text(f.tip_normal) + "\n";
    text += "    limits: [";
    for (int i = 0; i < 4; ++i)
      text += std::string(i ? ", " : "") + "[" + number(f.limits[i].lo()) + ", " +
              number(f.limits[i].hi()) + "]";
    text += "]\n";
  }
  write_text(path, text + couplings_text(hand.couplings));
}

Coupling paper_coupling(const std::string& finger, int first, int second) {
  Coupling c;
  c.first = finger + "_phi" + std::to_string(first);
  c.second = finger + "_phi" + std::to_string(second);
  return c;
}

void write_grasp_yaml(const Grasp& grasp, const std::string& hand_path, const std::string& path) {
  std::string text = "hand: \"" + hand_path + "\"\ncontacts:\n";
  for (const Contact& c : grasp.contacts)
    text += "  - {finger: " + c.finger + ", point: " + vector_text(c.point) +
            ", normal: " + vector_text(c.normal) + "}\n";
  write_text(path, text + couplings_text(grasp.couplings));
}

}  // namespace allgrasp
