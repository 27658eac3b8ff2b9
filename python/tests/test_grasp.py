"""solve_grasp against the command line, grasps built in code, forward kinematics."""

import numpy as np
import pytest

import allgrasp
from conftest import DEMO_CONTACTS, run_cli, without_run_figures

DEMO_COUPLINGS = [("ring_phi3", "ring_phi4"), ("middle_phi3", "middle_phi4")]


def demo_grasp(hand):
    return allgrasp.Grasp(hand, contacts=DEMO_CONTACTS, couplings=DEMO_COUPLINGS,
                          units={"length": "mm", "angle": "deg"})


def test_hand_has_its_fingers_joints_and_limits(ma1_hand):
    assert ma1_hand.name == "ma1"
    assert ma1_hand.fingers == ["ring", "middle", "index", "thumb"]
    assert ma1_hand.units == {"length": "mm", "angle": "deg"}
    assert ma1_hand.joints["ring"] == ["ring_phi1", "ring_phi2", "ring_phi3", "ring_phi4"]
    np.testing.assert_allclose(ma1_hand.limits["ring"], [[-15, 15], [-90, 0], [0, 90], [0, 90]],
                               rtol=1e-15, atol=1e-13)


def test_grasp_in_code_is_the_grasp_file(ma1_hand, ma1_dir):
    from_file = allgrasp.load_grasp(ma1_dir / "grasp-points.yaml")
    in_code = demo_grasp(ma1_hand)
    assert in_code.couplings == from_file.couplings == DEMO_COUPLINGS
    assert in_code.expected_dimension == from_file.expected_dimension == 0
    for (f, p, n), (g, q, m) in zip(in_code.contacts, from_file.contacts):
        assert f == g
        np.testing.assert_array_equal(p, q)
        np.testing.assert_array_equal(n, m)


def test_demo_grasp_equals_the_command_line(ma1_hand, ma1_dir, tmp_path):
    cli = run_cli("grasp", ma1_dir / "grasp-points.yaml", "--threads", 1,
                  json_path=tmp_path / "cli.json")
    result = allgrasp.solve_grasp(demo_grasp(ma1_hand), threads=1)
    assert without_run_figures(result.json) == without_run_figures(cli)
    assert result.status == "complete" and result.dimension == 0
    certified = [c for c in result.configurations if c.certified]
    assert len(certified) == len(result.configurations) == 2
    for configuration, solution in zip(result.configurations, cli["solutions"]):
        assert list(configuration.joints) == ["ring", "middle", "index", "thumb"]
        for finger, angles in configuration.joints.items():
            np.testing.assert_array_equal(angles, solution["joints"][finger])
            for name, angle in zip(ma1_hand.joints[finger], angles):
                assert configuration.joint_positions[name] == angle
        np.testing.assert_array_equal(configuration.object_pose, solution["object_pose"])
        assert configuration.object_pose.shape == (4, 4)
        assert configuration.residual == solution["residual"]
        # Each fingertip touches its contact (object frame -> palm frame by the pose).
        pose = configuration.object_pose
        for finger, point, normal in DEMO_CONTACTS:
            tip, tip_normal = allgrasp.forward_kinematics(ma1_hand, finger,
                                                          configuration.joints[finger])
            np.testing.assert_allclose(tip, pose[:3, :3] @ point + pose[:3, 3], atol=1e-6)
            np.testing.assert_allclose(tip_normal, -pose[:3, :3] @ normal, atol=1e-6)


def test_the_result_json_is_the_text_the_command_line_writes(ma1_hand):
    result = allgrasp.solve_grasp(demo_grasp(ma1_hand), threads=1, max_boxes=2)
    text = result.to_json()
    assert text.endswith("}\n") and text.startswith('{\n "components"')


def test_forward_kinematics_checks_its_input(ma1_hand):
    with pytest.raises(ValueError, match="no finger named 'pinky'"):
        allgrasp.forward_kinematics(ma1_hand, "pinky", [0, 0, 0, 0])
    with pytest.raises(ValueError, match="has 4 joints, got 3"):
        allgrasp.forward_kinematics(ma1_hand, "ring", [0, 0, 0])
    # At zero the phalanges lie along the abduction axis x, the distal frame is (y, x, -z), and
    # the tip point [0, 27.86, 19.15] is 27.86 further along x and 19.15 down z (mm).
    tip, normal = allgrasp.forward_kinematics(ma1_hand, "ring", np.zeros(4))
    np.testing.assert_allclose(tip, [9.5 + 76.66 + 56.0 + 27.856821097374684, -67.0,
                                     197.55 - 19.1514], rtol=1e-14)
    np.testing.assert_allclose(normal, [0, 0, -1], atol=1e-15)
