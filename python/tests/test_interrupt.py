"""Searches release the interpreter's lock and stop cleanly on KeyboardInterrupt."""

import _thread
import threading
import time

import numpy as np
import pytest

import allgrasp
from conftest import SOURCE_DIR


@pytest.fixture(scope="module")
def long_grasp(ma1_dir):
    """A surface of configurations: minutes of search, so every stop below comes from the test."""
    return allgrasp.load_grasp(ma1_dir / "grasp-4contacts.yaml")


def test_ctrl_c_returns_the_stopped_result(long_grasp):
    timer = threading.Timer(1.0, _thread.interrupt_main)  # as Ctrl-C: SIGINT's handler's work
    start = time.monotonic()
    timer.start()
    try:
        result = allgrasp.solve_grasp(long_grasp, threads=1)
    finally:
        timer.cancel()
    assert result.status == "stopped"
    assert time.monotonic() - start < 30
    assert len(result.json["open_boxes"]) > 0  # the box in hand goes back, with any others


def test_ctrl_c_in_the_search_also_stops_the_refinement_of_the_best(long_grasp):
    # The stopped search's open boxes would be the refinement's (minutes of search) but for
    # the interrupt, which ends it at once as SIGINT does on the command line.
    timer = threading.Timer(1.0, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    try:
        result = allgrasp.solve_grasp(long_grasp, threads=1, best="limits", samples=2)
    finally:
        timer.cancel()
    assert result.status == "stopped"
    assert time.monotonic() - start < 30
    assert result.best.rounds == 0 and result.best.boxes_processed == 0
    assert not result.best.complete and not result.best.certified


def test_a_progress_callback_raising_keyboard_interrupt_stops_the_search(long_grasp):
    seen = []

    def progress(stats):
        seen.append(stats)
        raise KeyboardInterrupt

    result = allgrasp.solve_grasp(long_grasp, threads=2, time_limit=120, progress=progress)
    assert result.status == "stopped" and len(seen) == 1
    assert set(seen[0]) >= {"boxes_processed", "open_boxes", "solutions", "lp_solved", "seconds"}
    assert result.stats["wall_seconds"] < 60


def test_a_stopped_search_keeps_the_solutions_found_so_far():
    # The unit sphere at a fine sigma: millions of boxes, solution boxes from the start.
    sphere = SOURCE_DIR / "bench" / "curves" / "unit-sphere-surface.mbx"
    seen = []

    def progress(stats):
        seen.append(stats["solutions"])
        if stats["solutions"] >= 100:
            raise KeyboardInterrupt

    result = allgrasp.solve_system(sphere, sigma=0.002, threads=2, time_limit=120, progress=progress)
    assert result.status == "stopped"
    assert len(result.solutions) >= seen[-1] >= 100
    for solution in result.solutions:
        lo, hi = solution.box[:, 0], solution.box[:, 1]
        # Each box meets the sphere: x^2 + y^2 + z^2 over it spans 1.
        smallest = np.where((lo <= 0) & (hi >= 0), 0.0, np.minimum(lo**2, hi**2)).sum()
        largest = np.maximum(lo**2, hi**2).sum()
        assert smallest <= 1 <= largest


def test_other_exceptions_from_progress_stop_the_search_and_propagate(long_grasp):
    def progress(stats):
        raise RuntimeError("planner says no")

    with pytest.raises(RuntimeError, match="planner says no"):
        allgrasp.solve_grasp(long_grasp, threads=1, progress=progress)


def test_a_search_in_a_thread_does_not_block_other_threads(long_grasp):
    stop = threading.Event()
    results = []

    def progress(stats):
        if stop.is_set():
            raise KeyboardInterrupt

    worker = threading.Thread(
        target=lambda: results.append(allgrasp.solve_grasp(long_grasp, threads=1, progress=progress)))
    worker.start()
    # While the search runs, this thread keeps getting the interpreter every few milliseconds.
    largest_gap, last = 0.0, time.monotonic()
    end = last + 2.0
    while time.monotonic() < end:
        sum(range(1000))
        now = time.monotonic()
        largest_gap, last = max(largest_gap, now - last), now
    assert worker.is_alive()
    stop.set()
    worker.join(30)
    assert not worker.is_alive()
    assert results[0].status == "stopped"
    assert largest_gap < 1.0  # blocked, it would be the whole 2 s


def test_a_time_limit_stops_the_search(long_grasp):
    result = allgrasp.solve_grasp(long_grasp, threads=1, time_limit=1)
    assert result.status == "stopped"
    assert result.stats["wall_seconds"] < 10
