"""Where the tests find the package, the command line and the data. CTest sets
ALLGRASP_BINARY and ALLGRASP_SOURCE_DIR (python/CMakeLists.txt); run by hand, they default to
the checkout's build/. The MA-I grasps are written here (the numbers of ../shared/data/ma1,
which a fresh clone does not have) beside the shipped hand, so that the suite runs anywhere."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("ALLGRASP_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("ALLGRASP_BINARY", SOURCE_DIR / "build" / "allgrasp"))

# The MA-I hand of the paper's experiments (mm, deg), as shipped.
MA1_HAND = (SOURCE_DIR / "examples" / "ma1-hand.yaml").read_text()

# ../shared/data/ma1/grasp-points.yaml: two isolated configurations (the README's demo).
DEMO_CONTACTS = [
    ("ring", [20.610674095762587, -68.87104502553035, 36.66305109070897],
     [0.8290375725550414, 0.014637963728283247, 0.559001282028882]),
    ("middle", [13.584371162055437, -1.9630226145905256, 52.95839462207411],
     [0.6691306063588582, 0.01296966553599561, 0.7430316409209715]),
    ("index", [21.176002407614387, 64.79071438404839, 23.74616407080457],
     [0.7431448254773941, 0.01751579729387165, 0.6689013120119687]),
    ("thumb", [49.32095903262669, 7.978054766567631, -57.90371229527052],
     [0.9743700647852351, 0.052513780731073184, -0.21873563880571772]),
]
DEMO_COUPLINGS = [("ring", 3, 4), ("middle", 3, 4)]

# ../shared/data/ma1/grasp-4contacts.yaml: a surface of configurations (minutes of search).
SURFACE_CONTACTS = [
    ("ring", [125.8625, -67.0000, 218.5170], [0.7071, 0, 0.7071]),
    ("middle", [117.4179, 0.0000, 245.8564], [0.5165, 0, 0.8563]),
    ("index", [125.8623, 67.0000, 218.5168], [0.7071, 0, 0.7071]),
    ("thumb", [160.4200, 10.4509, 139.8173], [0.9778, 0.0542, -0.2023]),
]


def grasp_yaml(contacts, couplings=()):
    lines = ["hand: hand.yaml", "units: {length: mm, angle: deg}", "contacts:"]
    for finger, point, normal in contacts:
        lines.append(f"  - {{finger: {finger}, point: {json.dumps(point)}, normal: {json.dumps(normal)}}}")
    if couplings:
        lines.append("couplings:")
        lines += [f"  - {{finger: {f}, joints: [{a}, {b}]}}" for f, a, b in couplings]
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="session")
def ma1_dir(tmp_path_factory):
    """A folder with hand.yaml, grasp-points.yaml and grasp-4contacts.yaml of the MA-I hand."""
    folder = tmp_path_factory.mktemp("ma1")
    (folder / "hand.yaml").write_text(MA1_HAND)
    (folder / "grasp-points.yaml").write_text(grasp_yaml(DEMO_CONTACTS, DEMO_COUPLINGS))
    (folder / "grasp-4contacts.yaml").write_text(grasp_yaml(SURFACE_CONTACTS))
    return folder


@pytest.fixture(scope="session")
def ma1_hand(ma1_dir):
    import allgrasp
    return allgrasp.load_hand(ma1_dir / "hand.yaml")


def run_cli(*arguments, json_path):
    """Runs the command line and returns its JSON result."""
    subprocess.run([str(BINARY), *map(str, arguments), "--json", str(json_path)], check=True,
                   stderr=subprocess.DEVNULL)
    with open(json_path) as f:
        return json.load(f)


def without_run_figures(document):
    """The result less what differs from run to run (times, memory)."""
    document = dict(document)
    stats = dict(document["stats"])
    for key in ("wall_seconds", "peak_memory_mb"):
        stats.pop(key, None)
    document["stats"] = stats
    return document
