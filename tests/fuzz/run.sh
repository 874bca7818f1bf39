#!/usr/bin/env bash
# Runs every loader fuzzer for FUZZ_SECONDS (default 60) on a seed corpus of the shipped files.
# Usage: tests/fuzz/run.sh BUILD_DIR. Fails if any fuzzer finds a crash, leak, hang or sanitizer error.
set -euo pipefail
build="$1"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
seconds="${FUZZ_SECONDS:-60}"
work="$(mktemp -d)"
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
trap 'rm -rf "$work"' EXIT

declare -A seeds=(
  [vehicle]="$root/bodies/vehicle.yaml"
  [motion]="$root/motions"
  [scenario]="$root/scenarios"
)
for loader in vehicle motion scenario; do
  corpus="$work/$loader"
  mkdir -p "$corpus"
  cp -r ${seeds[$loader]} "$corpus/" 2>/dev/null || true
  find "$corpus" -mindepth 2 -type f -exec mv {} "$corpus/" \; 2>/dev/null || true
  echo "fuzzing the $loader loader for ${seconds}s"
  RIDERSIM_DATA_DIR="$root" "$build/tests/fuzz/fuzz_$loader" "$corpus" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -artifact_prefix="$artifacts/$loader-" -print_final_stats=1 2>"$work/$loader.log" || {
      tail -50 "$work/$loader.log"
      echo "fuzzer for the $loader loader failed; reproducer in $artifacts" >&2
      exit 1
    }
  grep -E "stat::number_of_executed_units|Done" "$work/$loader.log" | tail -2
done
echo "fuzzing: no crash, leak or hang found"
