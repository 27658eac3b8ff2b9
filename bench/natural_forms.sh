#!/usr/bin/env bash
# Each system of bench/pairs is a problem written as a user first would (squared distances,
# whole rotation matrices, products multiplied out); its line "// tuned-twin: FILE" names the
# same problem in the form the solver likes. This runs both with bench_systems on one thread,
# alternating, several repetitions, and prints the median seconds of each and their ratio
# (natural over tuned: the price of the natural form).
#
#   bench/natural_forms.sh [BUILD_DIR] [TIME_LIMIT_SECONDS] [--repetitions N]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
limit=300
repetitions=3
positional=0
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) repetitions="$2"; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    -*) echo "natural_forms.sh: unknown option $1" >&2; exit 2 ;;
    *)
      if [ $positional -eq 0 ]; then build="$1"; else limit="$1"; fi
      positional=$((positional + 1)); shift ;;
  esac
done
case "$repetitions" in ''|*[!0-9]*|0) echo "natural_forms.sh: --repetitions wants a positive integer" >&2; exit 2 ;; esac
bench="$build/bench/bench_systems"
[ -x "$bench" ] || { echo "natural_forms.sh: $bench is missing (make bench BUILD=$build)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# bench_systems' row: system expected found certified status boxes graphs LPs LPs/box pivots/LP seconds
run() { "$bench" --threads 1 --time-limit "$limit" "$1" | tail -1 >> "$work/$2"; }

pairs=()
for natural in "$here"/bench/pairs/*.mbx; do
  twin="$(sed -n 's|^// tuned-twin: *\(.*\)$|\1|p' "$natural" | head -1)"
  [ -n "$twin" ] || { echo "natural_forms.sh: $natural names no tuned-twin" >&2; exit 2; }
  twin="$(cd "$(dirname "$natural")" && realpath "$twin")"
  [ -f "$twin" ] || { echo "natural_forms.sh: $natural: tuned twin $twin is missing" >&2; exit 2; }
  pairs+=("$natural=$twin")
done
for ((rep = 0; rep < repetitions; ++rep)); do
  for pair in "${pairs[@]}"; do
    natural="${pair%%=*}"; twin="${pair#*=}"; key="$(basename "$natural" .mbx)"
    if [ $((rep % 2)) -eq 0 ]; then
      run "$natural" "$key.natural"; run "$twin" "$key.tuned"
    else
      run "$twin" "$key.tuned"; run "$natural" "$key.natural"
    fi
  done
done

echo "Natural against tuned forms, $(date -u '+%Y-%m-%d %H:%M UTC'), one thread, $repetitions repetitions alternating, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| natural form | found (certified) | boxes | LPs | s | tuned twin | found (certified) | boxes | LPs | s | natural / tuned |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for pair in "${pairs[@]}"; do
  natural="${pair%%=*}"; twin="${pair#*=}"; key="$(basename "$natural" .mbx)"
  python3 - "$work/$key.natural" "$work/$key.tuned" "$(basename "$natural")" "$(basename "$twin")" <<'PY'
import statistics, sys
def summary(path):
    rows = [l.split() for l in open(path)]
    if any(len(r) < 11 for r in rows):
        return None
    t = statistics.median(float(r[10]) for r in rows)
    stopped = any(r[4] != "complete" for r in rows)
    r = rows[0]
    return ("%s (%s)%s" % (r[2], r[3], "" if r[2] == r[1] or r[1] == "?" else " of " + r[1]),
            r[5], r[7], t, stopped)
n, t = summary(sys.argv[1]), summary(sys.argv[2])
cell = lambda s: [s[0], s[1], s[2], ("> " if s[4] else "") + "%.3g" % s[3]] if s else ["refused"] * 4
ratio = "%.2f" % (n[3] / t[3]) if n and t and t[3] > 0 else "-"
if n and t and (n[4] or t[4]): ratio = ("≥ " if n[4] and not t[4] else "~ ") + ratio
print("| " + " | ".join([sys.argv[3]] + cell(n) + [sys.argv[4]] + cell(t) + [ratio]) + " |")
PY
done
