// Collision classification (issue 29): the scene's solids and pairs, FCL's distances at
// configurations against distances computed by hand, and the rigorous box verdict against
// configurations sampled in thousands of random boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "allgrasp/hand/BoxCollision.hpp"
#include "allgrasp/hand/CollisionFilter.hpp"
#include "allgrasp/hand/CollisionQuery.hpp"
#include "allgrasp/hand/CollisionScene.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "hand/ma1_test_support.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::Rng;
using test::uniform;

// A finger of one joint about z through `joint`, its single link from there to `tip` (its axis
// to a radius short of it).
FingerModel stick(const std::string& name, const Eigen::Vector3d& joint, const Eigen::Vector3d& tip,
                  double radius) {
  FingerModel f;
  f.name = name;
  f.joints.push_back({name + "_joint", joint, Eigen::Vector3d::UnitZ(), Interval(-M_PI, M_PI)});
  f.tip = tip;
  // The fingertip normal along the link: its capsule's axis ends a radius short of the tip.
  f.tip_normal = (tip - joint).normalized();
  f.link_radius = radius;
  return f;
}

struct TwoSticks {
  HandModel hand;
  Grasp grasp;
};

// Finger a along x from the origin (axis 0.09 m long); finger b crosses over it at height h,
// from (0.05, -0.05, h) along +y (axis 0.09 m), both turning about z through their first point.
TwoSticks two_sticks(double h, double radius = 0.01) {
  TwoSticks s;
  s.hand.name = "sticks";
  s.hand.fingers.push_back(stick("a", {0, 0, 0}, {0.1, 0, 0}, radius));
  s.hand.fingers.push_back(stick("b", {0.05, -0.05, h}, {0.05, 0.05, h}, radius));
  s.grasp.contacts.push_back({"a", {0, 0, 0}, {0, 0, 1}});
  s.grasp.contacts.push_back({"b", {0, 0, 0.01}, {0, 0, 1}});
  return s;
}

HandConfiguration at_angles(double a, double b) {
  HandConfiguration c;
  c.joints = {{a}, {b}};
  return c;
}

// The distance between segments p0-p1 and q0-q1 by brute force (dense parameters, then the
// best cell refined): an estimate independent of FCL for random segments.
double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  double best = INFINITY, bt = 0, bs = 0;
  const int n = 200;
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= n; ++k) {
      const double t = double(i) / n, s = double(k) / n;
      const double d = ((p0 + t * (p1 - p0)) - (q0 + s * (q1 - q0))).norm();
      if (d < best) best = d, bt = t, bs = s;
    }
  // Alternating exact minimisation over t and s (convex: converges to the minimum).
  for (int it = 0; it < 2000; ++it) {
    const Eigen::Vector3d u = p1 - p0, v = q1 - q0;
    const Eigen::Vector3d q = q0 + bs * v;
    bt = std::clamp((q - p0).dot(u) / u.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector3d p = p0 + bt * u;
    bs = std::clamp((p - q0).dot(v) / v.squaredNorm(), 0.0, 1.0);
  }
  return std::min(best, ((p0 + bt * (p1 - p0)) - (q0 + bs * (q1 - q0))).norm());
}

TEST(Collision, TwoCapsuleFingersCrossAndNot) {
  // Crossing 0.05 apart: capsules of radius 0.01 clear each other by 0.03.
  {
    const TwoSticks s = two_sticks(0.05);
    const CollisionScene scene(s.hand, s.grasp);
    ASSERT_EQ(scene.pairs().size(), 1u);
    const CollisionVerdict v = classify_configuration(scene, at_angles(0, 0));
    EXPECT_EQ(v.kind, CollisionClass::kFree);
    EXPECT_EQ(v.first, "a_joint");
    EXPECT_EQ(v.second, "b_joint");
    EXPECT_NEAR(v.distance, 0.05 - 0.02, 1e-9);
    // Finger b turned by 30 degrees about its first point still crosses a's axis: the same
    // distance. Turned by 90 degrees it runs beside a, from (0.05, -0.05) to (-0.05, -0.05):
    // axes sqrt(0.05^2 + h^2) apart.
    EXPECT_NEAR(classify_configuration(scene, at_angles(0, M_PI / 6)).distance, 0.03, 1e-9);
    EXPECT_NEAR(classify_configuration(scene, at_angles(0, M_PI / 2)).distance,
                std::hypot(0.05, 0.05) - 0.02, 1e-9);
  }
  // Crossing 0.015 apart: they overlap by 0.005.
  {
    const TwoSticks s = two_sticks(0.015);
    const CollisionScene scene(s.hand, s.grasp);
    const CollisionVerdict v = classify_configuration(scene, at_angles(0, 0));
    EXPECT_EQ(v.kind, CollisionClass::kColliding);
    EXPECT_NEAR(v.distance, 0.015 - 0.02, 1e-9);
    // Turned away (b from (0.05, -0.05) towards -y), they no longer cross: axes
    // |(0.05, -0.05, 0.015)| apart, from b's first point to a's nearest point (0.05, 0, 0).
    const CollisionVerdict away = classify_configuration(scene, at_angles(0, M_PI));
    EXPECT_EQ(away.kind, CollisionClass::kFree);
    EXPECT_NEAR(away.distance, std::hypot(0.05, 0.015) - 0.02, 1e-9);
    // Exactly touching: too close to call.
    const TwoSticks touching = two_sticks(0.02);
    EXPECT_EQ(
        classify_configuration(CollisionScene(touching.hand, touching.grasp), at_angles(0, 0)).kind,
        CollisionClass::kUnknown);
  }
  // Random angles: FCL's distance is the segments' distance less the radii.
  Rng rng(29);
  const TwoSticks s = two_sticks(0.012);
  const CollisionScene scene(s.hand, s.grasp);
  int free = 0, colliding = 0;
  for (int k = 0; k < 200; ++k) {
    const double a = uniform(rng, -M_PI, M_PI), b = uniform(rng, -M_PI, M_PI);
    const Eigen::Isometry3d ma = finger_motion(s.hand.fingers[0], {a});
    const Eigen::Isometry3d mb = finger_motion(s.hand.fingers[1], {b});
    const double axes = segment_distance(
        ma * Eigen::Vector3d(0, 0, 0), ma * Eigen::Vector3d(0.09, 0, 0),
        mb * Eigen::Vector3d(0.05, -0.05, 0.012), mb * Eigen::Vector3d(0.05, 0.04, 0.012));
    const CollisionVerdict v = classify_configuration(scene, at_angles(a, b));
    EXPECT_NEAR(v.distance, axes - 0.02, 1e-9) << a << " " << b;
    EXPECT_EQ(v.kind, axes - 0.02 > 1e-9 ? CollisionClass::kFree : CollisionClass::kColliding);
    (v.kind == CollisionClass::kFree ? free : colliding)++;
  }
  EXPECT_GT(free, 20);
  EXPECT_GT(colliding, 20);
}

TEST(Collision, PairsSkipSharedJointsAndTheContact) {
  const HandModel hand =
      read_hand_yaml(std::string(ALLGRASP_SOURCE_DIR) + "/examples/ma1-hand.yaml");
  Grasp grasp;
  grasp.contacts = {{"index", {0, 0, 0}, {0, 0, 1}}, {"thumb", {0, 0, 0}, {0, 0, 1}}};
  Solid sphere;
  sphere.radius = 0.02;
  grasp.object = sphere;
  const CollisionScene scene(hand, grasp);
  // The paper's finger: abduction and first flexion share a point, so three links (after
  // phi2, phi3, phi4), and a shortened fingertip for the object.
  std::vector<std::string> names;
  for (const SceneSolid& s : scene.solids()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"index_phi2", "index_phi3", "index_phi4", "index_phi4",
                                             "thumb_phi2", "thumb_phi3", "thumb_phi4", "thumb_phi4",
                                             "object"}));
  auto tested = [&](int a, int b) {
    for (const SolidPair& p : scene.pairs())
      if ((p.first == a && p.second == b) || (p.first == b && p.second == a)) return true;
    return false;
  };
  EXPECT_FALSE(tested(0, 1));  // consecutive links share a joint
  EXPECT_TRUE(tested(0, 2));   // proximal and distal do not
  EXPECT_TRUE(tested(2, 6));   // two fingertips
  EXPECT_TRUE(tested(0, 8));
  EXPECT_FALSE(tested(2, 8));  // the whole fingertip against the object: no
  EXPECT_TRUE(tested(3, 8));   // short of the contact: yes
  EXPECT_FALSE(tested(3, 6));  // the short fingertip is for the object only
  // The fingertip's axis ends a radius inside the contact point, along the fingertip normal;
  // the short one a radius before that.
  const Solid& tip = scene.solids()[3].solid;
  const Solid& full = scene.solids()[2].solid;
  const FingerModel& index = hand.fingers[2];
  const double r = index.link_radius;
  EXPECT_LT(
      ((index.tip_frame * index.tip - r * (index.tip_frame.linear() * index.tip_normal)) - full.to)
          .norm(),
      1e-12);
  EXPECT_NEAR((full.to - tip.to).norm(), r, 1e-12);
}

// Two links of a finger with only a short link between them (shorter than their two radii)
// meet around it by construction: not tested; with a long one between, tested.
TEST(Collision, LinksAcrossAShortLinkAreNotTested) {
  for (const double middle : {0.005, 0.05}) {
    FingerModel f = stick("f", {0, 0, 0}, {0.15 + middle, 0, 0}, 0.01);
    f.joints.push_back({"f_2", {0.05, 0, 0}, Eigen::Vector3d::UnitY(), Interval(-1, 1)});
    f.joints.push_back({"f_3", {0.05 + middle, 0, 0}, Eigen::Vector3d::UnitY(), Interval(-1, 1)});
    HandModel hand;
    hand.fingers.push_back(f);
    Grasp grasp;
    grasp.contacts.push_back({"f", {0, 0, 0}, {1, 0, 0}});
    const CollisionScene scene(hand, grasp);
    ASSERT_EQ(scene.solids().size(), 4u);  // three links and the tip short of its end
    EXPECT_EQ(scene.pairs().size(), middle < 0.02 ? 0u : 1u) << middle;
  }
}

TEST(Collision, PalmBoxAndObjectSphere) {
  // Finger a over a palm box below it, finger b's tip on an object sphere.
  TwoSticks s = two_sticks(0.3);
  Solid palm;
  palm.shape = Solid::Shape::kBox;
  palm.center = {0.05, 0, -0.05};
  palm.half_size = {0.05, 0.05, 0.02};  // top face at z = -0.03
  s.hand.palm = palm;
  // The palm tests a's link? It is a's first link, which shares the base joint: not tested.
  // Give finger a a second joint so that its second link is tested against the palm.
  FingerModel& a = s.hand.fingers[0];
  a.joints.push_back({"a_second", {0.1, 0, 0}, Eigen::Vector3d::UnitY(), Interval(-M_PI, M_PI)});
  a.tip = {0.2, 0, 0};
  Solid ball;
  ball.center = {0, 0, 0};
  ball.radius = 0.05;
  s.grasp.object = ball;
  const CollisionScene scene(s.hand, s.grasp);
  HandConfiguration c;
  c.joints = {{0, 0}, {0}};
  // The object far away: the closest pair is a's second link and the palm box, 0.03 - 0.01.
  c.object_pose.topRightCorner<3, 1>() << 1, 1, 1;
  CollisionVerdict v = classify_configuration(scene, c);
  EXPECT_EQ(v.kind, CollisionClass::kFree);
  EXPECT_EQ(v.first, "a_second");
  EXPECT_EQ(v.second, "palm");
  EXPECT_NEAR(v.distance, 0.02, 1e-9);
  // Bent down by 90 degrees about y (x towards -z) at x = 0.1: the link goes into the box's
  // side region: from (0.1, 0, 0) to (0.1, 0, -0.1); the box spans x up to 0.1.
  c.joints = {{0, M_PI / 2}, {0}};
  v = classify_configuration(scene, c);
  EXPECT_EQ(v.kind, CollisionClass::kColliding);
  EXPECT_NEAR(v.distance, -0.01, 1e-6);
  // b's contact point (0.05, 0.05, 0.3), fingertip normal +y (along the link), on the sphere:
  // its centre at (0.05, 0.1, 0.3). b's axis ends at y = 0.04, its capsule tangent there to
  // the sphere; tested against it up to y = 0.03: 0.07 - 0.05 - 0.01 apart.
  c.joints = {{0, 0}, {0}};
  c.object_pose.topRightCorner<3, 1>() << 0.05, 0.1, 0.3;
  v = classify_configuration(scene, c);
  EXPECT_EQ(v.kind, CollisionClass::kFree) << v.first << " " << v.second << " " << v.distance;
  EXPECT_EQ(v.first, "b_joint");
  EXPECT_EQ(v.second, "object");
  EXPECT_NEAR(v.distance, 0.01, 1e-9);
  // The object moved onto the finger's middle: b's axis 0.03 from the centre.
  c.object_pose.topRightCorner<3, 1>() << 0.05, 0.0, 0.33;
  v = classify_configuration(scene, c);
  EXPECT_EQ(v.kind, CollisionClass::kColliding);
  EXPECT_EQ(v.second, "object");
  EXPECT_NEAR(v.distance, 0.03 - 0.06, 1e-9);
}

// A box around a configuration: each joint's cosine and sine over an arc of half-width w, the
// object axes within delta, the origin within epsilon; configurations sampled inside it.
struct RandomBox {
  Box box;
  std::vector<std::vector<std::pair<double, double>>> arcs;  // per finger, per joint
  Eigen::Matrix3d rotation;
  double delta = 0;
  Eigen::Vector3d origin;
  double epsilon = 0;
};

RandomBox random_box(const GraspFormulation& f, const HandModel& hand, const Grasp& grasp,
                     Rng& rng) {
  RandomBox r;
  r.box = Box(f.system.size(), Interval(-1e3, 1e3));
  const double widths[] = {1e-4, 0.01, 0.05, 0.2, 0.5};
  const double w = widths[test::uniform_int(rng, 0, 4)];
  for (std::size_t j = 0; j < f.fingers.size(); ++j) {
    const FingerModel& m =
        hand.fingers[static_cast<std::size_t>(hand.find(grasp.contacts[j].finger))];
    r.arcs.emplace_back();
    for (int i = 0; i < m.joint_count(); ++i) {
      const Interval& limits = m.joints[static_cast<std::size_t>(i)].limits;
      const double theta = uniform(rng, limits.lo(), limits.hi());
      const double half = w * uniform(rng, 0.1, 1.0);
      r.arcs.back().emplace_back(theta - half, theta + half);
      const Interval arc(theta - half, theta + half);
      r.box[static_cast<std::size_t>(f.fingers[j].cosine[static_cast<std::size_t>(i)])] = cos(arc);
      r.box[static_cast<std::size_t>(f.fingers[j].sine[static_cast<std::size_t>(i)])] = sin(arc);
    }
  }
  const Eigen::Vector3d axis = Eigen::Vector3d::Random().normalized();
  r.rotation = Eigen::AngleAxisd(uniform(rng, -M_PI, M_PI), axis).matrix();
  r.delta = w * uniform(rng, 0.1, 1.0);
  r.origin =
      Eigen::Vector3d(uniform(rng, 0.0, 0.12), uniform(rng, -0.08, 0.1), uniform(rng, 0.1, 0.35));
  r.epsilon = 0.05 * w;
  for (int k = 0; k < 3; ++k) {
    r.box[static_cast<std::size_t>(f.o1[k])] =
        Interval(r.rotation(k, 0) - r.delta, r.rotation(k, 0) + r.delta);
    r.box[static_cast<std::size_t>(f.o2[k])] =
        Interval(r.rotation(k, 1) - r.delta, r.rotation(k, 1) + r.delta);
    r.box[static_cast<std::size_t>(f.origin[k])] = Interval(
        (r.origin[k] - r.epsilon) / f.length_scale, (r.origin[k] + r.epsilon) / f.length_scale);
  }
  return r;
}

HandConfiguration sample(const RandomBox& r, const GraspFormulation& f, Rng& rng) {
  HandConfiguration c;
  for (const auto& arcs : r.arcs) {
    c.joints.emplace_back();
    for (const auto& [lo, hi] : arcs) c.joints.back().push_back(uniform(rng, lo, hi));
  }
  // A rotation by at most delta moves each axis by at most delta (every component too).
  const Eigen::Vector3d axis = Eigen::Vector3d::Random().normalized();
  const Eigen::Matrix3d R =
      r.rotation * Eigen::AngleAxisd(uniform(rng, 0, 0.999 * r.delta), axis).matrix();
  c.object_pose.topLeftCorner<3, 3>() = R;
  Eigen::Vector3d o0;
  for (int k = 0; k < 3; ++k) {
    const Interval& b = r.box[static_cast<std::size_t>(f.origin[k])];
    o0[k] = uniform(rng, b.lo(), b.hi()) * f.length_scale;
  }
  c.object_pose.topRightCorner<3, 1>() = o0;
  return c;
}

// The rigorous verdict is never contradicted: thousands of random boxes over the MA-I hand
// with a palm box and an object sphere (and a box object), configurations sampled in each.
TEST(Collision, BoxVerdictNeverContradictedBySamples) {
  HandModel hand = read_hand_yaml(std::string(ALLGRASP_SOURCE_DIR) + "/examples/ma1-hand.yaml");
  Solid palm;
  palm.shape = Solid::Shape::kBox;
  palm.center = {-0.01, 0, 0.12};
  palm.half_size = {0.01, 0.1, 0.1};
  hand.palm = palm;
  Grasp grasp;
  for (const char* finger : {"ring", "middle", "index", "thumb"})
    grasp.contacts.push_back({finger, {0.01, 0, 0}, {1, 0, 0}});
  const GraspFormulation f = formulate_grasp(hand, grasp);
  Rng rng(2929);
  int verdicts[3] = {0, 0, 0};
  for (int shape = 0; shape < 3; ++shape) {
    Solid object;
    object.shape = shape == 0   ? Solid::Shape::kSphere
                   : shape == 1 ? Solid::Shape::kBox
                                : Solid::Shape::kCapsule;
    object.radius = 0.03;
    object.half_size = {0.02, 0.04, 0.03};
    object.center = {0.01, 0, 0};
    object.from = {0, -0.03, 0};
    object.to = {0, 0.03, 0.02};
    grasp.object = object;
    const CollisionScene scene(hand, grasp);
    for (int b = 0; b < 700; ++b) {
      const RandomBox r = random_box(f, hand, grasp, rng);
      const CollisionClass verdict = classify_box(scene, f, r.box);
      ++verdicts[static_cast<int>(verdict)];
      if (verdict == CollisionClass::kUnknown) continue;
      for (int k = 0; k < 8; ++k) {
        const HandConfiguration c = sample(r, f, rng);
        const CollisionVerdict at = classify_configuration(scene, c);
        if (verdict == CollisionClass::kFree) {
          ASSERT_NE(at.kind, CollisionClass::kColliding)
              << "box " << b << " free, but " << at.first << "-" << at.second << " " << at.distance;
        } else {
          ASSERT_NE(at.kind, CollisionClass::kFree)
              << "box " << b << " colliding, but free: " << at.first << "-" << at.second << " "
              << at.distance << " shape " << shape;
        }
      }
    }
  }
  // The test means something only if both verdicts occur often.
  EXPECT_GT(verdicts[static_cast<int>(CollisionClass::kFree)], 200);
  EXPECT_GT(verdicts[static_cast<int>(CollisionClass::kColliding)], 200);
}

// Point boxes (tight around one configuration) agree with the point classification wherever
// the latter is clear.
TEST(Collision, TightBoxesAgreeWithPoints) {
  const TwoSticks s = two_sticks(0.012);
  const CollisionScene scene(s.hand, s.grasp);
  const GraspFormulation f = formulate_grasp(s.hand, s.grasp);
  Rng rng(7);
  int proven = 0, colliding = 0;
  for (int k = 0; k < 300; ++k) {
    const double a = uniform(rng, -M_PI, M_PI), b = uniform(rng, -M_PI, M_PI);
    Box box(f.system.size(), Interval(-1, 1));
    box[static_cast<std::size_t>(f.fingers[0].cosine[0])] = cos(Interval(a));
    box[static_cast<std::size_t>(f.fingers[0].sine[0])] = sin(Interval(a));
    box[static_cast<std::size_t>(f.fingers[1].cosine[0])] = cos(Interval(b));
    box[static_cast<std::size_t>(f.fingers[1].sine[0])] = sin(Interval(b));
    const CollisionVerdict v = classify_configuration(scene, at_angles(a, b));
    const CollisionClass c = classify_box(scene, f, box);
    if (c != CollisionClass::kUnknown) {
      EXPECT_EQ(c, v.kind) << a << " " << b << " " << v.distance;
    }
    // Clear by more than the pieces' size: proven.
    if (v.distance > 0.03) {
      EXPECT_EQ(c, CollisionClass::kFree) << a << " " << b << " " << v.distance;
    }
    proven += c != CollisionClass::kUnknown;
    colliding += c == CollisionClass::kColliding;
  }
  EXPECT_GT(proven, 150);
  EXPECT_GT(colliding, 10);
}

}  // namespace
}  // namespace allgrasp
