"""Results of allgrasp searches: the JSON the command line writes, read into objects whose
numbers are numpy arrays. Every number is in the units the result names (``result.units``):
those of the grasp (for a grasp file, its ``units:``; for ``Grasp(...)``, its ``units``)."""

import json

import numpy as np


def _pose(rows):
    return np.array(rows, dtype=float).reshape(4, 4)


def _finger_joints(joints, fingers):
    """{finger: 1-D array} in the grasp's finger order (the JSON's is alphabetical)."""
    order = [f for f in fingers if f in joints] + [f for f in joints if f not in fingers]
    return {f: np.array(joints[f], dtype=float) for f in order}


def _joint_positions(entry, joints, joint_names):
    """{joint name: angle}: the JSON's own when it has them, else from the hand's names."""
    if "joint_positions" in entry:
        return {name: float(angle) for name, angle in entry["joint_positions"].items()}
    positions = {}
    for finger, angles in joints.items():
        for name, angle in zip(joint_names.get(finger, ()), angles):
            positions[name] = float(angle)
    return positions


def _read_configuration(target, entry, fingers, joint_names):
    """Sets joints, joint_positions, object_pose, wrist_pose and residual from a JSON entry."""
    target.joints = _finger_joints(entry["joints"], fingers)
    target.joint_positions = _joint_positions(entry, target.joints, joint_names)
    target.object_pose = _pose(entry["object_pose"])
    target.wrist_pose = _pose(entry["wrist_pose"]) if "wrist_pose" in entry else None
    target.residual = dict(entry["residual"])


class Configuration:
    """One hand configuration of a grasp result (one solution box).

    joints: {finger: 1-D array of its joint angles, palm to tip}, in the grasp's finger order.
    joint_positions: {joint name: angle} over the grasp's fingers (what a controller takes).
    object_pose: T_ho, the object's pose in the palm frame (4x4 array).
    wrist_pose: T_wh (4x4) when the grasp gives object_in_world, else None.
    certified: the box is proven to hold exactly one configuration (Krawczyk).
    residual: {'distance', 'normal_angle'}: how far the decoded configuration is from the
        contacts (forward kinematics).
    component: index into the result's components.
    box: {variable: [lo, hi]} of the solution box over the grasp's system.
    """

    __slots__ = ("joints", "joint_positions", "object_pose", "wrist_pose", "certified",
                 "residual", "component", "box")

    def __init__(self, entry, fingers, joint_names):
        _read_configuration(self, entry, fingers, joint_names)
        self.certified = bool(entry["certified"])
        self.component = int(entry["component"])
        self.box = {name: np.array(bounds, dtype=float) for name, bounds in entry["box"].items()}

    def __repr__(self):
        joints = ", ".join(f"{f}={np.array2string(a, precision=3)}" for f, a in self.joints.items())
        return f"<Configuration {'certified' if self.certified else 'uncertified'} {joints}>"


class SampledConfiguration:
    """A configuration spread over the grasp's set (solve_grasp(samples=N)), refined from a
    solution box onto the equations and within every limit.

    joints, joint_positions, object_pose, wrist_pose: as Configuration.
    residual: {'distance', 'normal_angle', 'equations'}; 'equations' is the largest |equation|
        at it (<= 1e-9, the system's scaled units).
    component: that of the solution box it was refined from; solution: that box's index.
    """

    __slots__ = ("joints", "joint_positions", "object_pose", "wrist_pose", "residual",
                 "component", "solution")

    def __init__(self, entry, fingers, joint_names):
        _read_configuration(self, entry, fingers, joint_names)
        self.component = int(entry["component"])
        self.solution = int(entry["solution"])

    def __repr__(self):
        return f"<SampledConfiguration component {self.component}>"


class BestConfiguration:
    """The best configuration for an objective (solve_grasp(best=...)), as the JSON's "best"
    (docs/formats.md, "Best configuration and samples").

    objective (as given), sense ('minimise' or 'maximise'), unit, tolerance.
    found: a configuration was found; certified: no configuration is better by more than the
        tolerance; complete: no box that may hold a better one is left unsearched (found False
        and complete True: the grasp has no configuration).
    value (None unless found), bound (proven; None when no box was left), gap (None unless
        both).
    joints, joint_positions, object_pose, wrist_pose, residual: the configuration, as
        Configuration (None unless found); residual also has 'equations'.
    boxes_processed, rounds: the refinement's work.
    """

    __slots__ = ("objective", "sense", "unit", "tolerance", "found", "certified", "complete",
                 "value", "bound", "gap", "joints", "joint_positions", "object_pose",
                 "wrist_pose", "residual", "boxes_processed", "rounds")

    def __init__(self, entry, fingers, joint_names):
        self.objective = entry["objective"]
        self.sense = entry["sense"]
        self.unit = entry["unit"]
        self.tolerance = float(entry["tolerance"])
        self.found = bool(entry["found"])
        self.certified = bool(entry["certified"])
        self.complete = bool(entry["complete"])
        self.value = float(entry["value"]) if "value" in entry else None
        self.bound = float(entry["bound"]) if "bound" in entry else None
        self.gap = float(entry["gap"]) if "gap" in entry else None
        self.joints = self.joint_positions = self.object_pose = None
        self.wrist_pose = self.residual = None
        if self.found:
            _read_configuration(self, entry, fingers, joint_names)
        self.boxes_processed = int(entry["boxes_processed"])
        self.rounds = int(entry["rounds"])

    def __repr__(self):
        if not self.found:
            return (f"<BestConfiguration {self.objective}: "
                    f"{'no configuration' if self.complete else 'none found'}>")
        bound = "none" if self.bound is None else f"{self.bound:.6g}"
        return (f"<BestConfiguration {self.objective}: value {self.value:.6g}, bound {bound}, "
                f"{'certified' if self.certified else 'not certified'}>")


class CurvePath:
    """A curve component's configurations in order along the curve, resampled by arc length.

    joints: {finger: array of shape (points, joints)}; object_poses: shape (points, 4, 4);
    arc_length: shape (points,); within_limits: bool array, False where a joint is past a
    limit; at_limit: per point, the joints at a limit ({'finger', 'joint', 'side'});
    pieces: array of [first, last] point indices, the stretches within every limit;
    closed, branch_points, length, largest_residual as in the JSON.
    """

    __slots__ = ("joints", "object_poses", "arc_length", "within_limits", "at_limit",
                 "pieces", "closed", "branch_points", "length", "largest_residual")

    def __init__(self, component, fingers):
        points = component["path"]
        names = list(_finger_joints(points[0]["joints"], fingers)) if points else []
        self.joints = {f: np.array([p["joints"][f] for p in points], dtype=float) for f in names}
        self.object_poses = np.array([p["object_pose"] for p in points], dtype=float)
        self.arc_length = np.array([p["arc_length"] for p in points], dtype=float)
        self.within_limits = np.array([p["within_limits"] for p in points], dtype=bool)
        self.at_limit = [p["at_limit"] for p in points]
        self.pieces = np.array(component["pieces"], dtype=int).reshape(-1, 2)
        self.closed = bool(component["closed"])
        self.branch_points = np.array(component["branch_points"], dtype=int)
        self.length = float(component["length"])
        self.largest_residual = float(component["largest_residual"])

    def __len__(self):
        return len(self.arc_length)

    def __repr__(self):
        return (f"<CurvePath {len(self)} points, length {self.length:.4g}"
                f"{', closed' if self.closed else ''}>")


class Component:
    """Touching solution boxes: kind ('point', 'curve' or 'surface'), boxes (indices into the
    configurations or solutions), local_dimension, and for grasps matches_dimension, extent
    (each joint's and the object origin's range) and, for a traced curve, path (CurvePath)."""

    __slots__ = ("kind", "boxes", "local_dimension", "matches_dimension", "extent", "path")

    def __init__(self, component, fingers=()):
        self.kind = component["kind"]
        self.boxes = np.array(component["boxes"], dtype=int)
        self.local_dimension = int(component["local_dimension"])
        self.matches_dimension = component.get("matches_dimension")
        extent = component.get("extent")
        self.extent = None
        if extent is not None:
            self.extent = {
                "joints": {f: np.array(r, dtype=float).reshape(-1, 2)
                           for f, r in _finger_joints(extent["joints"], fingers).items()},
                "object_origin": np.array(extent["object_origin"], dtype=float),
            }
        self.path = CurvePath(component, fingers) if "path" in component else None

    def __repr__(self):
        return f"<Component {self.kind}, {len(self.boxes)} boxes>"


class _Result:
    def __init__(self, text):
        self._text = text
        self.json = json.loads(text)  # the result as the command line writes it, parsed
        self.status = self.json["status"]
        self.stats = dict(self.json["stats"])

    @property
    def complete(self):
        """True when the search covered the whole domain (status 'complete')."""
        return self.status == "complete"

    def to_json(self):
        """The JSON text the command line writes for the same input and settings."""
        return self._text


class GraspResult(_Result):
    """The configurations of a hand realising a grasp (solve_grasp).

    status: 'complete' (every configuration found) or 'stopped' (time limit, Ctrl-C: those
    found so far). dimension: the expected dimension of the configurations (0 isolated, 1
    curves, 2 surfaces). units, configurations (Configuration), components (Component),
    stats (boxes, LPs, seconds...); json (the parsed JSON) and to_json() (its text).
    best: the BestConfiguration for solve_grasp(best=...), else None. samples: the
    SampledConfiguration list of solve_grasp(samples=N) (empty without).
    """

    def __init__(self, text, joint_names):
        super().__init__(text)
        document = self.json
        fingers = [c["finger"] for c in document["contacts"]]
        self.dimension = int(document["dimension"])
        self.units = dict(document["units"])
        self.configurations = [Configuration(s, fingers, joint_names)
                               for s in document["solutions"]]
        self.components = [Component(c, fingers) for c in document["components"]]
        self.best = (BestConfiguration(document["best"], fingers, joint_names)
                     if "best" in document else None)
        self.samples = [SampledConfiguration(s, fingers, joint_names)
                        for s in document.get("samples", [])]

    @property
    def paths(self):
        """The traced curve paths (CurvePath), one per curve component that has one."""
        return [c.path for c in self.components if c.path is not None]

    def __repr__(self):
        return (f"<GraspResult {self.status}, dimension {self.dimension}, "
                f"{len(self.configurations)} configurations, {len(self.components)} components>")


class SystemSolution:
    """A solution box of a polynomial system: box (array of shape (variables, 2), in the
    order of SystemResult.variables), angles ({name: [lo, hi]} of the system's angles),
    certified (proven to hold exactly one solution), component."""

    __slots__ = ("box", "angles", "certified", "component")

    def __init__(self, entry, variables):
        self.box = np.array([entry["box"][v] for v in variables], dtype=float).reshape(-1, 2)
        self.angles = {n: np.array(b, dtype=float) for n, b in entry.get("angles", {}).items()}
        self.certified = bool(entry["certified"])
        self.component = int(entry.get("component", -1))

    @property
    def midpoint(self):
        """The box's centre (one value per variable)."""
        return self.box.mean(axis=1)

    def __repr__(self):
        return f"<SystemSolution {'certified' if self.certified else 'uncertified'} {self.midpoint}>"


class SystemResult(_Result):
    """The real solutions of a polynomial system (solve_system): status, variables (names),
    solutions (SystemSolution), components, stats; json and to_json()."""

    def __init__(self, text):
        super().__init__(text)
        document = self.json
        self.variables = list(document["variables"])
        self.solutions = [SystemSolution(s, self.variables) for s in document["solutions"]]
        self.components = [Component(c) for c in document.get("components", [])]

    def __repr__(self):
        return f"<SystemResult {self.status}, {len(self.solutions)} solutions>"
