#!/usr/bin/env bash
# Runs one libFuzzer harness (docs/reliability.md) for SECONDS, then minimises its corpus.
#   fuzz/run.sh minibex|hand_yaml|grasp_yaml|checkpoint|robot_description SECONDS [BUILD_DIR]
# BUILD_DIR (default build-asan) is configured with clang, -DALLGRASP_FUZZ=ON and
# -DALLGRASP_SANITIZE=address,undefined (scripts/sanitize.sh address does it). The corpus kept in
# fuzz/corpus/HARNESS grows from the project's own files (bench/, examples/, fuzz/seeds/, and
# checkpoints written at run time; robot_description also from the URDF and MJCF hands of
# ../shared/data/hands when present, copied into BUILD_DIR at run time); crashes land in
# BUILD_DIR/fuzz-artifacts/HARNESS/ and are made regression inputs in fuzz/regressions/HARNESS/
# by hand, once understood. FUZZ_TIMEOUT (default 20) is the wall-clock seconds an input may take:
# raise it when the fuzzer runs at nice 19 on a busy machine, where a starved input is not slow.
set -euo pipefail
cd "$(dirname "$0")/.."
harness="${1:?usage: fuzz/run.sh HARNESS SECONDS [BUILD_DIR]}"
seconds="${2:?usage: fuzz/run.sh HARNESS SECONDS [BUILD_DIR]}"
build="${3:-build-asan}"
fuzzer="$build/fuzz/${harness}_fuzzer"
[ -x "$fuzzer" ] || { echo "run.sh: no $fuzzer (build the 'fuzzers' target)" >&2; exit 2; }
corpus="fuzz/corpus/$harness"
artifacts="$build/fuzz-artifacts/$harness/"
mkdir -p "$corpus" "$artifacts"
seeds=()
max_len=16384
case "$harness" in
  minibex) seeds=(bench/systems bench/curves examples) ;;
  hand_yaml | grasp_yaml) seeds=("fuzz/seeds/$harness") ;;
  checkpoint)
    # Checkpoints of the harness's system at several stages, written by the program itself
    # (so they carry the current fingerprint and checksum).
    dir="$build/fuzz-seeds/checkpoint"
    mkdir -p "$dir"
    for boxes in 1 2 4 8 0; do
      "$build/allgrasp" solve examples/planar-2r-ik.mbx --max-boxes "$boxes" \
        --checkpoint "$dir/after-$boxes.checkpoint" --json /dev/null 2>/dev/null
    done
    seeds=("$dir")
    ;;
  robot_description)
    seeds=("fuzz/seeds/$harness")
    # The published hands (about 20 KB each) when the shared data is there; only their URDF
    # and MJCF files, not their licences.
    dir="$build/fuzz-seeds/robot_description"
    rm -rf "$dir" && mkdir -p "$dir"
    find ../shared/data/hands \( -name '*.urdf' -o -name '*.xml' \) -exec cp {} "$dir" \; \
      2>/dev/null || true
    seeds+=("$dir")
    max_len=32768
    ;;
  *) echo "run.sh: unknown harness '$harness'" >&2; exit 2 ;;
esac
log="$build/fuzz-$harness.log"
"$fuzzer" "$corpus" "${seeds[@]}" -max_total_time="$seconds" -max_len="$max_len" \
  -timeout="${FUZZ_TIMEOUT:-20}" -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts" >"$log" 2>&1 || {
  tail -n 60 "$log"
  echo "run.sh: $harness found a crash: see $artifacts" >&2
  exit 1
}
# The shared hands' text stays in ../shared: inputs grown from them (any sharing a line of 24 or
# more characters with them) are not kept in the project's corpus; the next run finds them again.
if [ "$harness" = robot_description ] && [ -n "$(ls "$dir")" ]; then
  lines="$build/fuzz-seeds/robot_description.lines"
  cat "$dir"/* | sed 's/^[[:space:]]*//;s/[[:space:]]*$//' | awk 'length >= 24' | sort -u >"$lines"
  grep -l -r -F -f "$lines" "$corpus" | xargs -r rm -f
fi
# Minimise: keep only inputs that add coverage.
merged="$build/fuzz-merge-$harness"
rm -rf "$merged" && mkdir -p "$merged"
"$fuzzer" -merge=1 "$merged" "$corpus" >"$build/fuzz-merge-$harness.log" 2>&1
rm -rf "$corpus" && mv "$merged" "$corpus"
grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|cov:" "$log" | tail -n 3
echo "$harness: $(ls "$corpus" | wc -l) inputs kept in $corpus"
