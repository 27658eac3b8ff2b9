"""A hand read from a robot description (the Allegro URDF of ../shared/data/hands): joint names
and limits as the URDF gives them, forward kinematics of every finger (the thumb a general
chain) against the contacts `allgrasp plant` made, couplings by joint name."""

import math

import numpy as np
import pytest

import allgrasp
from conftest import SOURCE_DIR

HAND = SOURCE_DIR / "examples" / "allegro-hand.yaml"
URDF = SOURCE_DIR / ".." / "shared" / "data" / "hands" / "allegro" / \
    "allegro_hand_description_right.urdf"
pytestmark = pytest.mark.skipif(not URDF.exists(), reason=f"{URDF} is absent")

# examples/allegro-grasp.plant.json: the configuration (rad) and the object origin (mm, identity
# rotation) behind examples/allegro-grasp.yaml.
PLANTED = {"index": [0.1, 0.6, 0.5, 0.5], "middle": [0.0, 0.7, 0.4, 0.4],
           "ring": [-0.1, 0.8, 0.6, 0.3], "thumb": [1.2, 0.5, 0.3, 0.4]}
OBJECT_ORIGIN = np.array([60.0, 0.0, 100.0])


@pytest.fixture(scope="module")
def allegro():
    return allgrasp.load_hand(HAND)


def test_joints_and_limits_come_from_the_urdf(allegro):
    assert allegro.fingers == ["index", "middle", "ring", "thumb"]
    assert allegro.joints["index"] == ["joint_0.0", "joint_1.0", "joint_2.0", "joint_3.0"]
    assert allegro.joints["thumb"] == ["joint_12.0", "joint_13.0", "joint_14.0", "joint_15.0"]
    limits = allegro.limits["thumb"]
    assert limits.shape == (4, 2)
    # joint_12.0 of the URDF: lower 0.263, upper 1.396 rad; the hand file's angles are degrees.
    assert limits[0] == pytest.approx([math.degrees(0.263), math.degrees(1.396)], abs=1e-9)
    assert allegro.couplings == []


def test_forward_kinematics_reproduces_the_planted_contacts(allegro):
    grasp = allgrasp.load_grasp(SOURCE_DIR / "examples" / "allegro-grasp.yaml", hand=allegro)
    contacts = {finger: (point, normal) for finger, point, normal in grasp.contacts}
    for finger, angles in PLANTED.items():
        point, normal = allgrasp.forward_kinematics(allegro, finger,
                                                    [math.degrees(a) for a in angles])
        object_point, object_normal = contacts[finger]
        assert point - OBJECT_ORIGIN == pytest.approx(object_point, abs=1e-9), finger
        # The fingertip's outward normal opposes the object's at the contact.
        assert normal == pytest.approx(-object_normal, abs=1e-12), finger


def test_forward_kinematics_checks_the_angle_count(allegro):
    with pytest.raises(ValueError, match="finger 'thumb' has 4 joints, got 3 angles"):
        allgrasp.forward_kinematics(allegro, "thumb", [0, 0, 0])


def test_couplings_by_joint_name(allegro):
    contacts = [(f, p, n) for f, p, n in
                allgrasp.load_grasp(SOURCE_DIR / "examples" / "allegro-grasp.yaml").contacts]
    plain = allgrasp.Grasp(allegro, contacts, couplings=[("joint_2.0", "joint_3.0")])
    assert plain.couplings == [("joint_2.0", "joint_3.0")]
    same = allgrasp.Grasp(allegro, contacts, couplings=[("joint_2.0", "joint_3.0", 1, 0)])
    assert same.couplings == plain.couplings
    assert same.expected_dimension == plain.expected_dimension == 1
    # The grasp's units are the hand's (mm, deg): the offset reads and comes back in degrees.
    mirrored = allgrasp.Grasp(allegro, contacts, couplings=[("joint_6.0", "joint_7.0", -1, 10)])
    assert mirrored.couplings == [("joint_6.0", "joint_7.0", -1.0, pytest.approx(10.0))]


def test_bad_couplings_name_the_field(allegro):
    contacts = allgrasp.load_grasp(SOURCE_DIR / "examples" / "allegro-grasp.yaml").contacts
    with pytest.raises(ValueError, match=r"Grasp: couplings\[0\]\[1\]: no joint named 'joint_99'"):
        allgrasp.Grasp(allegro, contacts, couplings=[("joint_2.0", "joint_99")])
    with pytest.raises(ValueError, match=r"Grasp: couplings\[0\].*ratio"):
        allgrasp.Grasp(allegro, contacts, couplings=[("joint_2.0", "joint_3.0", 2, 0)])
    with pytest.raises(ValueError, match=r"Grasp: couplings\[1\]: a coupling is"):
        allgrasp.Grasp(allegro, contacts, couplings=[("joint_2.0", "joint_3.0"), ("joint_6.0",)])
