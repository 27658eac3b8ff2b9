"""allgrasp: every configuration of a robot hand that realises a precision grasp, and a
complete solver for polynomial systems (Rosales, Porta, Suarez, Ros, "Finding all valid hand
configurations for a given precision grasp").

    import allgrasp
    hand = allgrasp.load_hand("hand.yaml")
    grasp = allgrasp.Grasp(hand, contacts=[("index", [20.0, 64.0, 23.0], [0.74, 0.02, 0.67]), ...])
    result = allgrasp.solve_grasp(grasp)
    for configuration in result.configurations:
        print(configuration.joints, configuration.object_pose)

Searches run with the interpreter's lock released; Ctrl-C (KeyboardInterrupt) stops one
cleanly and returns its result so far (status 'stopped'). Bad input raises ValueError with the
command line's message (file, field, what is wrong). Numbers are in the units of the hand or
grasp (Hand.units, Grasp.units, result.units).
"""

import os as _os

from . import _core
from ._core import Grasp, Hand, forward_kinematics, keep_freed_memory_for_reuse, load_grasp, load_hand
from ._results import (BestConfiguration, Component, Configuration, CurvePath, GraspResult,
                       SampledConfiguration, SystemResult, SystemSolution)

__all__ = [
    "BestConfiguration", "Component", "Configuration", "CurvePath", "Grasp", "GraspResult",
    "Hand", "SampledConfiguration", "SystemResult", "SystemSolution", "forward_kinematics",
    "keep_freed_memory_for_reuse", "load_grasp", "load_hand", "solve_grasp", "solve_system",
]


def solve_grasp(grasp, sigma=None, threads=None, time_limit=None, progress=None, *,
                max_boxes=None, path_spacing=None, best=None, best_tolerance=None,
                best_max_boxes=None, samples=0):
    """Every configuration of the grasp's hand realising the grasp, as `allgrasp grasp`.

    sigma: width of the solution boxes (default: 1e-6 for isolated configurations, 0.05 for
        curves and surfaces). threads: worker threads (default: all cores). time_limit:
        seconds for the whole call, the refinement of best included (default: none), then
        status 'stopped'. max_boxes: stop after so many boxes.
    path_spacing: arc length between a curve path's points (default: sigma).
    best: also find the best configuration for an objective, written as the command line's
        --best takes it: "nearest:NAME=VALUE[@WEIGHT],..." (the grasp's angle unit),
        "nearest:FILE.json", "limits" or "object:X,Y,Z" (palm frame, the grasp's length
        unit); result.best. best_tolerance, best_max_boxes: as --best-tolerance (default
        1e-3) and --best-max-boxes (default 200000). Ctrl-C, in the search or after it,
        stops the refinement too (the best so far, not certified). samples: also give so many configurations spread over the set
        (result.samples).
    progress: called now and then (in this thread) with a dict of the running statistics
        (boxes_processed, open_boxes, solutions, lp_solved, seconds...); raising
        KeyboardInterrupt from it stops the search (the result so far is returned), any other
        exception stops it and propagates.
    Returns a GraspResult; result.to_json() is what the command line writes.
    """
    text = _core.solve_grasp(grasp, sigma=sigma, threads=threads, time_limit=time_limit,
                             max_boxes=max_boxes, path_spacing=path_spacing, best=best,
                             best_tolerance=best_tolerance, best_max_boxes=best_max_boxes,
                             samples=samples, progress=progress)
    return GraspResult(text, grasp.hand.joints)


def _is_system_text(text_or_path):
    if isinstance(text_or_path, _os.PathLike):
        return False
    return "\n" in text_or_path or ";" in text_or_path


def solve_system(text_or_path, sigma=None, threads=None, time_limit=None, progress=None, *,
                 max_boxes=None):
    """Every real solution of a Minibex system in its domain, as `allgrasp solve`.

    text_or_path: the system's text (a string with a newline or a ';'), or a file's path
        (a string or os.PathLike).
    sigma: width of the solution boxes (default 1e-6); threads, time_limit, max_boxes and
        progress as for solve_grasp. Returns a SystemResult; result.to_json() is what the
        command line writes.
    """
    is_text = _is_system_text(text_or_path)
    source = text_or_path if is_text else _os.fspath(text_or_path)
    text = _core.solve_system(source, not is_text, sigma=sigma, threads=threads,
                              time_limit=time_limit, max_boxes=max_boxes, progress=progress)
    return SystemResult(text)
