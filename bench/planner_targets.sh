#!/usr/bin/env bash
# What a planner asks of a surface and a volume (issue 26): `--best nearest` (joints nearest
# bench/ma1-mid-range.json, every MA-I joint mid-range) and `--best limits`, each with
# `--samples 50`, on MA-I grasp-4contacts (two-dimensional; ../shared/data, skipped when absent)
# and examples/ma1-three-finger.yaml (three-dimensional), at sigma 0.5. Prints per run: the
# search's status, the best value, its proven bound and gap, certified, the samples (count,
# largest residual) and the wall seconds.
#   bench/planner_targets.sh [BUILD_DIR] [THREADS]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
threads="${2:-2}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
grasps=("$here/examples/ma1-three-finger.yaml")
four="$here/../shared/data/ma1/grasp-4contacts.yaml"
if [ -f "$four" ]; then grasps+=("$four"); else echo "planner targets: $four absent, skipped"; fi
printf '%-22s %-16s %-9s %10s %10s %9s %-9s %7s %10s %8s\n' grasp objective status value bound \
  gap certified samples residual seconds
for g in "${grasps[@]}"; do
  for objective in "nearest:$here/bench/ma1-mid-range.json" limits; do
    start=$(date +%s.%N)
    "$build/allgrasp" grasp "$g" --sigma 0.5 --threads "$threads" --best "$objective" \
      --samples 50 --json "$out/r.json" 2>/dev/null
    end=$(date +%s.%N)
    /usr/bin/python3 - "$out/r.json" "$(basename "$g")" "${objective%%:*}" "$start" "$end" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
b, s = r["best"], r["samples"]
residual = max((x["residual"]["equations"] for x in s), default=float("nan"))
print(f"{sys.argv[2]:<22} {sys.argv[3]:<16} {r['status']:<9} {b['value']:10.6f} {b['bound']:10.6f} "
      f"{b['gap']:9.2e} {str(b['certified']).lower():<9} {len(s):7d} {residual:10.1e} "
      f"{float(sys.argv[5]) - float(sys.argv[4]):8.1f}")
PY
  done
done
