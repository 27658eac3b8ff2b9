#include "hand_bindings.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/system/InputError.hpp"

namespace py = pybind11;

namespace allgrasp::python {

namespace {

// The name Grasp(...) gives a grasp built in code, in its errors ("Grasp: contacts[0].finger").
constexpr const char* kCodeGraspName = "Grasp";

// The joints of a finger by name, from the palm to the tip.
std::vector<std::string> joint_names(const FingerModel& finger) {
  std::vector<std::string> names;
  for (const auto& joint : finger.joints) names.push_back(joint.name);
  return names;
}

py::dict units_dict(const Units& units) {
  py::dict d;
  d["length"] = units.length;
  d["angle"] = units.angle;
  return d;
}

// A coupling as (jointA, jointB) when jointB = jointA, else (jointA, jointB, ratio, offset)
// with the offset in `units`' angle unit.
py::tuple coupling_tuple(const Coupling& c, const Units& units) {
  if (c.ratio == 1 && c.offset == 0) return py::make_tuple(c.first, c.second);
  return py::make_tuple(c.first, c.second, c.ratio, c.offset / units.radians_per_angle());
}

py::list couplings_list(const std::vector<Coupling>& couplings, const Units& units) {
  py::list out;
  for (const auto& c : couplings) out.append(coupling_tuple(c, units));
  return out;
}

// A Python value (numbers, strings, sequences, mappings, numpy arrays) as JSON, for the grasp
// document; `field` names it in errors.
nlohmann::json to_json(const py::handle& value, const std::string& field) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value)) return value.cast<long long>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::hasattr(value, "tolist")) return to_json(value.attr("tolist")(), field);  // numpy
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      const std::string name = py::str(key);
      out[name] = to_json(item, field + "." + name);
    }
    return out;
  }
  if (py::isinstance<py::sequence>(value)) {
    nlohmann::json out = nlohmann::json::array();
    const auto sequence = value.cast<py::sequence>();
    for (std::size_t i = 0; i < sequence.size(); ++i)
      out.push_back(to_json(sequence[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }
  if (PyNumber_Check(value.ptr())) return py::reinterpret_borrow<py::object>(value).cast<double>();
  throw InputError(std::string(kCodeGraspName) + ": " + field,
                   "cannot read a " + std::string(py::str(value.get_type().attr("__name__"))));
}

// A contact given as (finger, point, normal) or {"finger", "point", "normal"}.
nlohmann::json contact_json(const py::handle& contact, const std::string& field) {
  if (py::isinstance<py::dict>(contact)) return to_json(contact, field);
  if (!py::isinstance<py::sequence>(contact) || py::isinstance<py::str>(contact) ||
      py::len(contact) != 3)
    throw InputError(std::string(kCodeGraspName) + ": " + field,
                     "a contact is (finger, point, normal) or a dict with those keys");
  const auto c = contact.cast<py::sequence>();
  return {{"finger", to_json(c[0], field + ".finger")},
          {"point", to_json(c[1], field + ".point")},
          {"normal", to_json(c[2], field + ".normal")}};
}

// A coupling given as joint names (jointA, jointB) meaning jointB = jointA, as (jointA, jointB,
// ratio, offset) meaning jointB = ratio jointA + offset, or as the grasp file writes it.
nlohmann::json coupling_json(const HandModel& hand, const py::handle& coupling,
                             const std::string& field) {
  if (py::isinstance<py::dict>(coupling)) return to_json(coupling, field);
  const std::string where = std::string(kCodeGraspName) + ": " + field;
  if (!py::isinstance<py::sequence>(coupling) || py::isinstance<py::str>(coupling) ||
      (py::len(coupling) != 2 && py::len(coupling) != 4))
    throw InputError(where,
                     "a coupling is (jointA, jointB), (jointA, jointB, ratio, offset) or a dict");
  const auto c = coupling.cast<py::sequence>();
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string name = py::str(c[k]);
    if (!hand.find_joint(name).found())
      throw InputError(where + "[" + std::to_string(k) + "]",
                       "no joint named '" + name + "' in hand '" + hand.name + "'");
    joints.push_back(name);
  }
  nlohmann::json out = {{"joints", joints}};
  if (py::len(coupling) == 4) {
    out["ratio"] = to_json(c[2], field + "[2]");
    out["offset"] = to_json(c[3], field + "[3]");
  }
  return out;
}

PythonGrasp make_grasp(const PythonHand& hand, const py::sequence& contacts,
                       const py::sequence& couplings, const py::object& object_in_world,
                       const py::object& units) {
  // The grasp is read as the document a grasp file would hold, so that it is checked, and
  // converted to metres and radians, exactly as a file is.
  nlohmann::json document;
  document["units"] = units.is_none() ? nlohmann::json{{"length", hand.model->units.length},
                                                       {"angle", hand.model->units.angle}}
                                      : to_json(units, "units");
  document["contacts"] = nlohmann::json::array();
  for (std::size_t i = 0; i < contacts.size(); ++i)
    document["contacts"].push_back(
        contact_json(py::object(contacts[i]), "contacts[" + std::to_string(i) + "]"));
  if (couplings.size() > 0) {
    document["couplings"] = nlohmann::json::array();
    for (std::size_t i = 0; i < couplings.size(); ++i)
      document["couplings"].push_back(coupling_json(*hand.model, py::object(couplings[i]),
                                                    "couplings[" + std::to_string(i) + "]"));
  }
  if (!object_in_world.is_none())
    document["object_in_world"] = to_json(object_in_world, "object_in_world");
  PythonGrasp out{hand.model, parse_grasp_yaml(document.dump(), kCodeGraspName)};
  check_grasp_against_hand(out.grasp, *out.hand);
  resolve_coupling_names(out.grasp.couplings, *out.hand, out.grasp.file);
  return out;
}

const FingerModel& finger_of(const HandModel& hand, const std::string& name) {
  const int f = hand.find(name);
  if (f < 0) {
    std::string names;
    for (const auto& finger : hand.fingers) names += (names.empty() ? "" : ", ") + finger.name;
    throw InputError("finger", "no finger named '" + name + "' in hand '" + hand.name +
                                   "' (fingers: " + names + ")");
  }
  return hand.fingers[static_cast<std::size_t>(f)];
}

// The fingertip's contact point and outward normal (palm frame) at the given joint angles,
// all in the hand's units.
py::tuple forward_kinematics(const PythonHand& hand, const std::string& finger_name,
                             const std::vector<double>& joints) {
  const HandModel& model = *hand.model;
  const FingerModel& finger = finger_of(model, finger_name);
  const std::size_t count = joint_names(finger).size();
  if (joints.size() != count)
    throw InputError("joints", "finger '" + finger.name + "' has " + std::to_string(count) +
                                   " joints, got " + std::to_string(joints.size()) + " angles");
  std::vector<double> theta(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i)
    theta[i] = joints[i] * model.units.radians_per_angle();
  const FingertipContact tip = finger_contact(finger, theta);
  const Eigen::Vector3d point = tip.point / model.units.metres_per_length();
  return py::make_tuple(point, tip.normal);
}

// A path given as str or os.PathLike.
std::string path_text(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

py::dict joints_dict(const HandModel& hand) {
  py::dict d;
  for (const auto& f : hand.fingers) d[py::str(f.name)] = joint_names(f);
  return d;
}

py::dict limits_dict(const HandModel& hand) {
  py::dict d;
  const double angle = hand.units.radians_per_angle();
  for (const auto& f : hand.fingers) {
    Eigen::MatrixX2d limits(static_cast<Eigen::Index>(f.joints.size()), 2);
    for (std::size_t i = 0; i < f.joints.size(); ++i) {
      limits(static_cast<Eigen::Index>(i), 0) = f.joints[i].limits.lo() / angle;
      limits(static_cast<Eigen::Index>(i), 1) = f.joints[i].limits.hi() / angle;
    }
    d[py::str(f.name)] = limits;
  }
  return d;
}

std::string hand_repr(const HandModel& hand) {
  std::string fingers;
  for (const auto& f : hand.fingers) fingers += (fingers.empty() ? "'" : ", '") + f.name + "'";
  return "<allgrasp.Hand '" + hand.name + "' fingers [" + fingers + "]>";
}

py::list contacts_list(const Grasp& grasp) {
  py::list out;
  for (const auto& c : grasp.contacts) {
    const Eigen::Vector3d point = c.point / grasp.units.metres_per_length();
    out.append(py::make_tuple(c.finger, point, c.normal));
  }
  return out;
}

py::object object_in_world(const Grasp& grasp) {
  if (!grasp.object_in_world) return py::none();
  Eigen::Matrix4d t = *grasp.object_in_world;
  t.topRightCorner<3, 1>() /= grasp.units.metres_per_length();
  return py::cast(t);
}

}  // namespace

void bind_hand(py::module_& m) {
  py::class_<PythonHand>(m, "Hand", R"(A robot hand: its fingers, their joints and limits.

Made by load_hand(path). Numbers are in the hand file's units (Hand.units).)")
      .def_property_readonly(
          "name", [](const PythonHand& h) { return h.model->name; }, "The hand's name.")
      .def_property_readonly(
          "file", [](const PythonHand& h) { return h.model->file; }, "The file it was read from.")
      .def_property_readonly(
          "units", [](const PythonHand& h) { return units_dict(h.model->units); },
          "{'length': 'm' or 'mm', 'angle': 'rad' or 'deg'}: the units of the hand file.")
      .def_property_readonly(
          "fingers",
          [](const PythonHand& h) {
            std::vector<std::string> names;
            for (const auto& f : h.model->fingers) names.push_back(f.name);
            return names;
          },
          "The fingers' names, in the hand file's order.")
      .def_property_readonly(
          "joints", [](const PythonHand& h) { return joints_dict(*h.model); },
          "{finger: [joint names]}, from the palm to the tip.")
      .def_property_readonly(
          "limits", [](const PythonHand& h) { return limits_dict(*h.model); },
          "{finger: array of shape (joints, 2)}: each joint's [lower, upper] limit, in the "
          "hand's angle unit.")
      .def_property_readonly(
          "couplings",
          [](const PythonHand& h) { return couplings_list(h.model->couplings, h.model->units); },
          "The hand's mechanical couplings: (jointA, jointB) for jointB = jointA, or (jointA, "
          "jointB, "
          "ratio, offset) for jointB = ratio jointA + offset (offset in the hand's angle unit).")
      .def("__repr__", [](const PythonHand& h) { return hand_repr(*h.model); });

  m.def(
      "load_hand",
      [](const py::object& path) {
        return PythonHand{std::make_shared<const HandModel>(read_hand_yaml(path_text(path)))};
      },
      py::arg("path"),
      R"(Reads a hand file (YAML, design.md section 4): fingers written out, or a robot
description (URDF or MJCF) with the palm and each finger's tip link.

Raises ValueError naming the file and the field when it is malformed.)");

  py::class_<PythonGrasp>(m, "Grasp", R"(A precision grasp: which finger touches the object where.

Grasp(hand, contacts, couplings=(), object_in_world=None, units=None)

contacts: a sequence of (finger, point, normal), or of dicts with those keys: the contact
    point and the outward normal of the object's surface, in the object frame.
couplings: joints to move together, each a pair of joint names (jointA, jointB) meaning
    jointB = jointA (names as in Hand.joints), (jointA, jointB, ratio, offset) meaning
    jointB = ratio jointA + offset (ratio 1 or -1, offset in the grasp's angle unit), or a
    dict as a grasp file writes it ({'finger': 'ring', 'joints': [3, 4]}).
object_in_world: the object's pose in the world (4x4), to get the wrist pose in results.
units: {'length': 'm'|'mm', 'angle': 'rad'|'deg'} of the points given here and of the
    results; by default the hand's units.

It is checked as a grasp file is: ValueError naming the field (e.g. "Grasp:
contacts[0].finger: no finger named 'pinky' ...") when something is wrong.)")
      .def(py::init(&make_grasp), py::arg("hand"), py::arg("contacts"),
           py::arg("couplings") = py::tuple(), py::arg("object_in_world") = py::none(),
           py::arg("units") = py::none())
      .def_property_readonly(
          "hand", [](const PythonGrasp& g) { return PythonHand{g.hand}; }, "The hand.")
      .def_property_readonly(
          "file", [](const PythonGrasp& g) { return g.grasp.file; },
          "The grasp file it was read from ('Grasp' when built in code).")
      .def_property_readonly(
          "units", [](const PythonGrasp& g) { return units_dict(g.grasp.units); },
          "The units of the contacts and of the results.")
      .def_property_readonly(
          "contacts", [](const PythonGrasp& g) { return contacts_list(g.grasp); },
          "[(finger, point, normal)] in the object frame, in the grasp's units.")
      .def_property_readonly(
          "couplings",
          [](const PythonGrasp& g) { return couplings_list(g.grasp.couplings, g.grasp.units); },
          "The grasp's couplings (besides the hand's), as Hand.couplings gives them.")
      .def_property_readonly(
          "object_in_world", [](const PythonGrasp& g) { return object_in_world(g.grasp); },
          "T_wo (4x4, the grasp's length unit), or None.")
      .def_property_readonly(
          "expected_dimension",
          [](const PythonGrasp& g) { return formulate_grasp(*g.hand, g.grasp).expected_dimension; },
          "6 - contacts - couplings among the grasp's fingers: 0 for isolated configurations, "
          "1 for curves, 2 for surfaces.")
      .def("__repr__", [](const PythonGrasp& g) {
        return "<allgrasp.Grasp on '" + g.hand->name + "', " +
               std::to_string(g.grasp.contacts.size()) + " contacts>";
      });

  m.def(
      "load_grasp",
      [](const py::object& path_object, const py::object& hand) {
        const std::string path = path_text(path_object);
        if (hand.is_none()) {
          GraspProblem p = read_grasp_problem(path);
          return PythonGrasp{std::make_shared<const HandModel>(std::move(p.hand)),
                             std::move(p.grasp)};
        }
        if (py::isinstance<PythonHand>(hand)) {
          PythonGrasp g{hand.cast<const PythonHand&>().model, read_grasp_yaml(path)};
          check_grasp_against_hand(g.grasp, *g.hand);
          return g;
        }
        GraspProblem p = read_grasp_problem(path, path_text(hand));
        return PythonGrasp{std::make_shared<const HandModel>(std::move(p.hand)),
                           std::move(p.grasp)};
      },
      py::arg("path"), py::arg("hand") = py::none(),
      R"(Reads a grasp file (YAML) with its hand: `hand` (a Hand or a hand file's path) or,
by default, the file's `hand:`. ValueError naming the file and field when malformed.)");

  m.def("forward_kinematics", &forward_kinematics, py::arg("hand"), py::arg("finger"),
        py::arg("joints"),
        R"(The fingertip's contact point and outward normal in the palm frame, (point, normal),
at the finger's joint angles `joints` (one per joint, as Hand.joints lists them), all in the
hand's units: e.g. to check a configuration of a result against its contacts.)");
}

}  // namespace allgrasp::python
