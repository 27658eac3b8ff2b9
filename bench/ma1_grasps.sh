#!/usr/bin/env bash
# Runs `allgrasp grasp` on the MA-I grasps of ../shared/data/ma1 (reference data of the
# developers, not shipped) and prints, per grasp: status, boxes, LPs, pivots per LP, solution
# boxes, components and seconds (python3 reads the results). The two-dimensional
# grasp-4contacts (minutes) only with --all.
#   bench/ma1_grasps.sh [BUILD_DIR] [THREADS] [--all]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
threads="${2:-2}"
all="${3:-}"
data="$here/../shared/data/ma1"
if [ ! -d "$data" ]; then
  echo "ma1 grasps: $data is absent (reference data of the developers, not shipped); skipping"
  exit 0
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
grasps=("grasp-points.yaml" "grasp-curve.yaml")
[ "$all" = "--all" ] && grasps+=("grasp-4contacts.yaml --sigma 0.1")
printf '%-22s %-9s %7s %9s %9s %9s %-28s %8s\n' grasp status boxes LPs pivots/LP solutions \
  components seconds
for g in "${grasps[@]}"; do
  read -r file extra <<<"$g"
  # shellcheck disable=SC2086
  "$build/allgrasp" grasp "$data/$file" --threads "$threads" $extra --json "$out/r.json" \
    2>/dev/null
  python3 - "$out/r.json" "$file" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s = r["stats"]
kinds = {}
for c in r["components"]:
    kinds.setdefault(c["kind"], []).append(str(len(c["boxes"])))
parts = " ".join(k + " " + "+".join(v) for k, v in sorted(kinds.items()))
print("%-22s %-9s %7d %9d %9.1f %9d %-28s %8.2f" % (sys.argv[2], r["status"], s["boxes_processed"],
      s["lp_solved"], s["lp_pivots"] / max(1, s["lp_solved"]), len(r["solutions"]), parts,
      s["wall_seconds"]))
PY
done
