#!/usr/bin/env python3
"""solve_grasp in one Python process against `allgrasp grasp`, alternating, on one grasp file:
per run, the wall seconds of the call (Python) and of the whole command (CLI), and each
search's own wall_seconds; then the ratio of the totals. Also the resident memory of the
Python process after each run (a leak would make it climb).

    PYTHONPATH=build/python python3 bench/python_vs_cli.py build/allgrasp GRASP.yaml
        [--threads N] [--runs R] [--max-boxes K]
"""

import argparse
import json
import subprocess
import tempfile
import time

import allgrasp


def resident_megabytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 2**20


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("grasp")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--max-boxes", type=int, default=0)
    arguments = parser.parse_args()
    allgrasp.keep_freed_memory_for_reuse()  # as the command line does
    grasp = allgrasp.load_grasp(arguments.grasp)
    command = [arguments.binary, "grasp", arguments.grasp, "--threads", str(arguments.threads)]
    if arguments.max_boxes:
        command += ["--max-boxes", str(arguments.max_boxes)]
    totals = {"python": 0.0, "cli": 0.0}
    print(f"{'run':>4} {'python s':>9} {'search s':>9} {'cli s':>9} {'search s':>9} {'RSS MB':>8}")
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        for run in range(arguments.runs):
            start = time.perf_counter()
            result = allgrasp.solve_grasp(grasp, threads=arguments.threads,
                                          max_boxes=arguments.max_boxes or None)
            python_seconds = time.perf_counter() - start
            start = time.perf_counter()
            subprocess.run(command + ["--json", out.name], check=True, stderr=subprocess.DEVNULL)
            cli_seconds = time.perf_counter() - start
            with open(out.name) as f:
                cli = json.load(f)
            totals["python"] += python_seconds
            totals["cli"] += cli_seconds
            print(f"{run:4d} {python_seconds:9.3f} {result.stats['wall_seconds']:9.3f} "
                  f"{cli_seconds:9.3f} {cli['stats']['wall_seconds']:9.3f} "
                  f"{resident_megabytes():8.1f}")
    print(f"python / cli: {totals['python'] / totals['cli']:.3f} "
          f"({totals['python']:.2f} s against {totals['cli']:.2f} s)")


if __name__ == "__main__":
    main()
