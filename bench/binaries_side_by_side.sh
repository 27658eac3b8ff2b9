#!/usr/bin/env bash
# Two builds of allgrasp on the same grasps, alternating (one process at a time), to measure
# a change: per run the wall and CPU seconds, boxes, LPs and solution boxes, then per grasp the
# ratio of the median CPU seconds (before / after: above 1, the change is faster). Grasps: the
# shipped real-hand examples (Allegro, LEAP) and any given after the repeat count.
#   bench/binaries_side_by_side.sh BEFORE_BINARY AFTER_BINARY [THREADS] [REPEAT] [TIME_LIMIT] [GRASP...]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
before="${1:?usage: bench/binaries_side_by_side.sh BEFORE AFTER [THREADS] [REPEAT] [TIME_LIMIT] [GRASP...]}"
after="${2:?usage: bench/binaries_side_by_side.sh BEFORE AFTER [THREADS] [REPEAT] [TIME_LIMIT] [GRASP...]}"
threads="${3:-2}"
repeat="${4:-3}"
limit="${5:-600}"
shift $(($# < 5 ? $# : 5))
grasps=("$@")
[ ${#grasps[@]} -eq 0 ] && grasps=("$here/examples/allegro-grasp.yaml")
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
printf '%-22s %-7s %9s %9s %-9s %7s %9s %9s\n' grasp binary wall cpu status boxes LPs solutions
for g in "${grasps[@]}"; do
  name="$(basename "$g")"
  for ((k = 0; k < repeat; ++k)); do
    for side in before after; do
      binary="$before"
      [ "$side" = after ] && binary="$after"
      /usr/bin/time -f '%U %S' -o "$out/time" "$binary" grasp "$g" --threads "$threads" \
        --time-limit "$limit" --json "$out/r.json" >/dev/null 2>&1 || true
      /usr/bin/python3 - "$out/r.json" "$out/time" "$name" "$side" <<'PY' | tee -a "$out/rows"
import json, sys
r = json.load(open(sys.argv[1]))
user, system = map(float, open(sys.argv[2]).read().split()[-2:])
s = r["stats"]
print("%-22s %-7s %9.2f %9.2f %-9s %7d %9d %9d" % (sys.argv[3], sys.argv[4], s["wall_seconds"],
      user + system, r["status"], s["boxes_processed"], s["lp_solved"], len(r["solutions"])))
PY
    done
  done
done
/usr/bin/python3 - "$out/rows" <<'PY'
import statistics, sys
cpu = {}
for line in open(sys.argv[1]):
    f = line.split()
    cpu.setdefault(f[0], {}).setdefault(f[1], []).append(float(f[3]))
for grasp, sides in cpu.items():
    b, a = statistics.median(sides["before"]), statistics.median(sides["after"])
    print("%-22s median CPU s before %.2f after %.2f  ratio before/after %.2f" % (grasp, b, a, b / a))
PY
