#!/usr/bin/env python3
"""The MA-I demo grasp from Python: load the hand, build the grasp in code, find every
configuration; then a grasp whose configurations form curves (only the ring finger coupled),
and plot the joint angles along the longest one (with matplotlib, when it is installed).

    python3 examples/ma1_grasp.py [PLOT.png]

The hand is examples/ma1-hand.yaml (the MA-I hand of ../shared/data/ma1/hand.yaml); the
contacts are those of grasp-points.yaml and grasp-curve.yaml there.
"""

import pathlib
import sys

import allgrasp

HAND = pathlib.Path(__file__).resolve().parent / "ma1-hand.yaml"
UNITS = {"length": "mm", "angle": "deg"}

# (finger, contact point, outward normal), in the object frame, mm.
POINTS_CONTACTS = [
    ("ring", [20.610674095762587, -68.87104502553035, 36.66305109070897],
     [0.8290375725550414, 0.014637963728283247, 0.559001282028882]),
    ("middle", [13.584371162055437, -1.9630226145905256, 52.95839462207411],
     [0.6691306063588582, 0.01296966553599561, 0.7430316409209715]),
    ("index", [21.176002407614387, 64.79071438404839, 23.74616407080457],
     [0.7431448254773941, 0.01751579729387165, 0.6689013120119687]),
    ("thumb", [49.32095903262669, 7.978054766567631, -57.90371229527052],
     [0.9743700647852351, 0.052513780731073184, -0.21873563880571772]),
]
CURVE_CONTACTS = [
    ("ring", [19.610674095762587, -68.87104502553035, 38.66305109070895],
     [0.8290375725550414, 0.014637963728283247, 0.559001282028882]),
    ("middle", [14.428013128558751, -2.0021560779754175, 52.716440006274844],
     [0.5877852522924732, 0.014119293400501092, 0.8088937771681424]),
    ("index", [20.176002407614384, 64.79071438404839, 25.746164070804546],
     [0.7431448254773941, 0.01751579729387165, 0.6689013120119687]),
    ("thumb", [48.32095903262669, 7.978054766567631, -55.90371229527055],
     [0.9743700647852351, 0.052513780731073184, -0.21873563880571772]),
]


def main(plot_file="ma1_curve.png"):
    allgrasp.keep_freed_memory_for_reuse()  # as the command line does (faster LPs)
    hand = allgrasp.load_hand(HAND)
    grasp = allgrasp.Grasp(hand, POINTS_CONTACTS, units=UNITS,
                           couplings=[("ring_phi3", "ring_phi4"), ("middle_phi3", "middle_phi4")])
    result = allgrasp.solve_grasp(grasp)
    print(f"{len(result.configurations)} configurations ({result.status}), joints in deg:")
    for c in result.configurations:
        joints = "  ".join(f"{f} {a.round(2)}" for f, a in c.joints.items())
        print(f"  {'certified' if c.certified else 'uncertified'}  {joints}"
              f"  object origin {c.object_pose[:3, 3].round(2)} mm")

    # With the middle finger uncoupled one more joint is free: curves of configurations.
    curve = allgrasp.solve_grasp(
        allgrasp.Grasp(hand, CURVE_CONTACTS, units=UNITS, couplings=[("ring_phi3", "ring_phi4")]))
    path = max(curve.paths, key=len)
    print(f"curves ({curve.status}): {len(curve.components)} components, the longest path "
          f"{len(path)} points, {len(path.pieces)} pieces within the joint limits")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot")
        return
    figure, axes = plt.subplots(figsize=(8, 5))
    for finger, angles in path.joints.items():
        for joint, name in enumerate(hand.joints[finger]):
            axes.plot(path.arc_length, angles[:, joint], label=name)
    axes.set_xlabel("arc length along the path (the system's variables)")
    axes.set_ylabel("joint angle (deg)")
    axes.legend(fontsize="small", ncol=4)
    figure.savefig(plot_file, dpi=120)
    print(f"wrote {plot_file}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
