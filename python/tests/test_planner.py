"""solve_grasp(best=..., samples=...): the command line's --best and --samples, from the same
C++ code, on the demo grasp (two isolated, certified configurations)."""

import time

import numpy as np
import pytest

import allgrasp
from conftest import run_cli


@pytest.fixture(scope="module")
def demo(ma1_dir):
    return allgrasp.load_grasp(ma1_dir / "grasp-points.yaml")


def test_nearest_each_certified_configuration_returns_it(demo):
    result = allgrasp.solve_grasp(demo, threads=2)
    # Without asking, no best and no sample.
    assert result.best is None and result.samples == []
    assert "best" not in result.json and "samples" not in result.json
    configurations = [c for c in result.configurations if c.certified]
    assert len(configurations) == 2
    for configuration in configurations:
        objective = "nearest:" + ",".join(f"{name}={angle!r}"
                                          for name, angle in configuration.joint_positions.items())
        best = allgrasp.solve_grasp(demo, threads=2, best=objective).best
        assert best.objective == objective and best.sense == "minimise"
        assert best.found and best.certified and best.complete
        assert 0 <= best.value < 1e-9 and best.bound <= best.value
        assert best.residual["equations"] <= 1e-9
        for finger, angles in configuration.joints.items():
            np.testing.assert_allclose(best.joints[finger], angles, rtol=0, atol=1e-3)  # deg
        np.testing.assert_allclose(best.object_pose, configuration.object_pose, rtol=0,
                                   atol=1e-3)
        # The other configuration is farther from these targets than the tolerance.
        other = next(c for c in configurations if c is not configuration)
        assert max(np.abs(other.joints["index"] - best.joints["index"])) > 1


def test_best_and_samples_are_the_command_lines(demo, ma1_dir, tmp_path):
    objective = "nearest:ring_phi2=-60"
    cli = run_cli("grasp", ma1_dir / "grasp-points.yaml", "--threads", 1, "--best", objective,
                  "--samples", 2, json_path=tmp_path / "cli.json")
    result = allgrasp.solve_grasp(demo, threads=1, best=objective, samples=2)
    expected, best = cli["best"], result.best
    assert best.found and expected["found"]
    assert (best.certified, best.complete) == (expected["certified"], expected["complete"])
    assert best.value == pytest.approx(expected["value"], rel=0, abs=1e-9)
    assert best.bound == pytest.approx(expected["bound"], rel=0, abs=1e-9)
    for finger, angles in expected["joints"].items():
        np.testing.assert_allclose(best.joints[finger], angles, rtol=0, atol=1e-9)
    for name, angle in expected["joint_positions"].items():
        assert best.joint_positions[name] == pytest.approx(angle, rel=0, abs=1e-9)
    assert len(result.samples) == len(cli["samples"]) == 2
    for sample, entry in zip(result.samples, cli["samples"]):
        assert sample.residual["equations"] <= 1e-9
        assert (sample.component, sample.solution) == (entry["component"], entry["solution"])
        for finger, angles in entry["joints"].items():
            np.testing.assert_allclose(sample.joints[finger], angles, rtol=0, atol=1e-9)
    # One sample per configuration: the two lie in different components.
    assert result.samples[0].component != result.samples[1].component


def test_samples_are_refined_onto_the_configurations(demo):
    result = allgrasp.solve_grasp(demo, threads=2, samples=5)
    assert result.best is None
    assert len(result.samples) == 2  # fewer when the boxes give fewer distinct ones
    for sample in result.samples:
        assert sample.residual["equations"] <= 1e-9
        assert sample.residual["distance"] < 1e-6
        match = result.configurations[sample.solution]
        assert sample.component == match.component
        for finger, angles in match.joints.items():
            np.testing.assert_allclose(sample.joints[finger], angles, rtol=0, atol=1e-3)


@pytest.mark.parametrize("objective", ["frobnicate", "", "nearest:", "nearest:ring_phi2",
                                       "nearest:no_such_joint=3", "nearest:ring_phi2=3@-1",
                                       "object:1,2", "limits:3", "nearest:/no/such/file.json"])
def test_a_malformed_objective_raises_naming_best_before_the_search(ma1_dir, objective):
    # A surface: minutes of search, so an answer within seconds comes before it.
    surface = allgrasp.load_grasp(ma1_dir / "grasp-4contacts.yaml")
    start = time.monotonic()
    with pytest.raises(ValueError, match=r"^best"):
        allgrasp.solve_grasp(surface, threads=1, best=objective)
    assert time.monotonic() - start < 10


def test_the_planner_settings_are_checked(demo):
    for keywords, message in [({"best": "limits", "best_tolerance": 0}, "best_tolerance: must be"),
                              ({"best": "limits", "best_max_boxes": 0}, "best_max_boxes: must be"),
                              ({"best_tolerance": 0.1}, "best_tolerance: needs best"),
                              ({"best_max_boxes": 10}, "best_max_boxes: needs best"),
                              ({"samples": -1}, "samples: must be non-negative")]:
        with pytest.raises(ValueError, match=message):
            allgrasp.solve_grasp(demo, threads=1, **keywords)
