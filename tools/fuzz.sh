#!/usr/bin/env bash
# tools/fuzz.sh BUILD_DIR SECONDS: runs every libFuzzer target of the fuzz preset for SECONDS
# each (docs/testing.md, "Fuzzing"). First each target replays its regression inputs
# (fuzz/regressions/TARGET/, the inputs that once failed), then it fuzzes from the generated
# seeds (tools/make_fuzz_corpus.py) and what earlier runs found (BUILD_DIR/fuzz-work/TARGET/).
# A crash, a sanitizer report, a leak, a run over 10 s or over 2 GiB fails the target; its
# input is kept in BUILD_DIR/fuzz-artifacts/TARGET/. Exit 1 when any target failed.
set -uo pipefail
build=${1:?usage: tools/fuzz.sh BUILD_DIR SECONDS}
seconds=${2:?usage: tools/fuzz.sh BUILD_DIR SECONDS}
src=$(cd "$(dirname "$0")/.." && pwd)

python3 "$src/tools/make_fuzz_corpus.py" "$build/fuzz-seeds" || exit 1
failed=()
for target in gltf glb shot curve; do
  bin="$build/fuzz/fuzz_$target"
  work="$build/fuzz-work/$target"
  artifacts="$build/fuzz-artifacts/$target"
  mkdir -p "$work" "$artifacts"
  dict=()
  case $target in
    gltf | glb) dict=(-dict="$src/fuzz/gltf.dict") ;;
    shot) dict=(-dict="$src/fuzz/shot.dict") ;;
  esac
  opts=(-timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artifacts/" -print_final_stats=1)
  regressions=("$src/fuzz/regressions/$target"/*)
  if [ -e "${regressions[0]}" ]; then
    echo "fuzz $target: replaying ${#regressions[@]} regression input(s)"
    if ! "$bin" "${opts[@]}" "${regressions[@]}" >"$build/fuzz-$target-replay.log" 2>&1; then
      tail -40 "$build/fuzz-$target-replay.log"
      failed+=("$target (regression)")
      continue
    fi
  fi
  echo "fuzz $target: ${seconds} s"
  if ! "$bin" "${opts[@]}" "${dict[@]}" -max_total_time="$seconds" "$work" \
      "$build/fuzz-seeds/$target" >"$build/fuzz-$target.log" 2>&1; then
    tail -60 "$build/fuzz-$target.log"
    failed+=("$target")
  fi
  grep -E '^stat::(number_of_executed_units|new_units_added)' "$build/fuzz-$target.log" |
    sed "s/^/  $target /"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $build/fuzz-artifacts/)" >&2
  exit 1
fi
echo "fuzz: every target ran ${seconds} s clean"
