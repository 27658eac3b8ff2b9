"""solve_system against the command line."""

import numpy as np

import allgrasp
from conftest import SOURCE_DIR, run_cli, without_run_figures

PLANAR_2R = SOURCE_DIR / "examples" / "planar-2r-ik.mbx"


def test_a_system_file_gives_what_the_command_line_writes(tmp_path):
    cli = run_cli("solve", PLANAR_2R, "--threads", 1, json_path=tmp_path / "cli.json")
    result = allgrasp.solve_system(PLANAR_2R, threads=1)
    assert without_run_figures(result.json) == without_run_figures(cli)
    assert result.status == "complete"
    assert len(result.solutions) == 2 and all(s.certified for s in result.solutions)
    assert result.variables == cli["variables"]
    for solution, expected in zip(result.solutions, cli["solutions"]):
        assert solution.box.shape == (len(result.variables), 2)
        np.testing.assert_array_equal(solution.box, [expected["box"][v] for v in result.variables])


def test_system_text_is_solved_as_the_file():
    text = PLANAR_2R.read_text()
    from_text = allgrasp.solve_system(text, threads=1)
    from_file = allgrasp.solve_system(str(PLANAR_2R), threads=1)
    assert without_run_figures(from_text.json) == without_run_figures(from_file.json)


def test_a_circle_meets_a_line_in_two_points():
    result = allgrasp.solve_system(
        "Variables x in [-2, 2]; y in [-2, 2]; Constraints x^2 + y^2 = 1; x = y; end", sigma=1e-8)
    assert result.complete
    points = sorted(s.midpoint[0] for s in result.solutions)
    np.testing.assert_allclose(points, [-np.sqrt(0.5), np.sqrt(0.5)], atol=1e-8)
