#!/usr/bin/env bash
# Are two builds' answers the same? Runs every shipped scenario (scenarios/*.yaml) and every case of the
# broken-input corpus (tests/data/broken/) with two ridersim binaries on this checkout's data, then
# compares:
#   - timeseries.csv, joint_loads.csv and events.csv byte for byte;
#   - summary.json value for value, less wall-clock times (keys containing "wall") and the files
#     written beside it; keys only the new build writes are allowed (and listed);
#   - everything a broken input prints (its diagnostics), and its exit status.
#
#   tests/compare_outputs.sh OLD_RIDERSIM NEW_RIDERSIM [WORK_FOLDER]
#   OLD_DATA_DIR=<checkout of the old commit> tests/compare_outputs.sh ...
#
# OLD_DATA_DIR: the old binary reads its own checkout's scenarios, bodies and broken inputs (a data file
# the new build extended, say a tire set of a new kind, would be refused by the old loader); scenarios
# and cases only the new checkout has are listed, not compared. Unset: both read this checkout.
#
# For a refactoring that must not change any answer: build the old commit, keep its binary, build the
# new one, run this. Exit 0 when everything matches, 1 with a list of differences otherwise.
# Pictures are not drawn (outputs.plots=false, no snapshots; no shipped scenario asks for a film): they follow from the states,
# which timeseries.csv and the summary cover, and drawing them would triple the time.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if [ $# -lt 2 ]; then
  echo "usage: tests/compare_outputs.sh OLD_RIDERSIM NEW_RIDERSIM [WORK_FOLDER]" >&2
  exit 2
fi
old="$(realpath "$1")"
new="$(realpath "$2")"
work="${3:-$(mktemp -d)}"
mkdir -p "$work"
work="$(realpath "$work")"
export RIDERSIM_DATA_DIR="$PWD"
old_data="$(realpath "${OLD_DATA_DIR:-$PWD}")"
# The snapshot section is replaced whole, so that a picture setting the old build does not know (e.g.
# outputs.snapshots.at_events) does not stop it.
no_pictures=(--set outputs.plots=false --set 'outputs.snapshots={times_s: [], every_s: 0}')
status=0

# ---- shipped scenarios
for scenario in scenarios/*.yaml; do
  name="$(basename "$scenario" .yaml)"
  if [ ! -f "$old_data/$scenario" ]; then
    echo "new scenario, not compared: $name"
    continue
  fi
  rm -rf "$work/old/$name" "$work/new/$name"
  # A fall is a valid answer (exit 3): compare it like any other.
  (cd "$old_data" && RIDERSIM_DATA_DIR="$old_data" "$old" run "$scenario" --out "$work/old/$name" \
    "${no_pictures[@]}" >"$work/old-$name.log" 2>&1) || true
  "$new" run "$scenario" --out "$work/new/$name" "${no_pictures[@]}" >"$work/new-$name.log" 2>&1 || true
  for table in timeseries.csv joint_loads.csv events.csv; do
    if [ -f "$work/old/$name/$table" ] || [ -f "$work/new/$name/$table" ]; then
      if ! cmp -s "$work/old/$name/$table" "$work/new/$name/$table"; then
        echo "DIFFERS: $name/$table"
        status=1
      fi
    fi
  done
  if ! python3 - "$work/old/$name/summary.json" "$work/new/$name/summary.json" "$name" "$old_data" "$PWD" <<'EOF'
import json, sys
old_file, new_file, name, old_root, new_root = sys.argv[1:6]
try:
    old = json.load(open(old_file))
    new = json.load(open(new_file))
except OSError as e:
    print(f"DIFFERS: {name}/summary.json: {e}")
    sys.exit(1)
ignored = ("wall", "breakdown_s", "pictures", "files")
diffs, added = [], []
def walk(a, b, path):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in a:
            if any(w in k for w in ignored):
                continue
            if k not in b:
                diffs.append(f"{path}{k}: missing in the new summary")
            else:
                walk(a[k], b[k], f"{path}{k}.")
        added.extend(f"{path}{k}" for k in b if k not in a and not any(w in k for w in ignored))
    elif isinstance(a, str) and isinstance(b, str) and a.replace(old_root, "<data>") == b.replace(new_root, "<data>"):
        pass  # the same file in each checkout
    elif a != b:
        diffs.append(f"{path[:-1]}: {json.dumps(a)[:80]} -> {json.dumps(b)[:80]}")
walk(old, new, "")
for d in diffs[:20]:
    print(f"DIFFERS: {name}/summary.json {d}")
if len(diffs) > 20:
    print(f"DIFFERS: {name}/summary.json and {len(diffs) - 20} more")
if added:
    print(f"added in {name}/summary.json: {', '.join(added[:12])}" + (" ..." if len(added) > 12 else ""))
sys.exit(1 if diffs else 0)
EOF
  then status=1; fi
done

# ---- broken inputs: the same diagnostics and exit status
corpus_differs=0
corpus_new=0
while IFS= read -r -d '' case_file; do
  if [ ! -f "$old_data/$case_file" ]; then
    corpus_new=$((corpus_new + 1))
    continue
  fi
  command="$(sed -n '2s/^# command: //p' "$case_file")"
  [ -n "$command" ] || command='run {file} --out {out}'
  outputs=()
  for side in old new; do
    bin="$old"; root="$old_data"
    [ "$side" = new ] && bin="$new" && root="$PWD"
    out="$work/broken-out"
    cwd="$work/broken-cwd"
    rm -rf "$out" "$cwd"
    mkdir -p "$cwd"
    line="${command//\{file\}/\'$root/$case_file\'}"
    line="${line//\{data\}/\'$root\'}"
    line="${line//\{out\}/\'$out\'}"
    set +e
    text="$(cd "$cwd" && eval "RIDERSIM_DATA_DIR='$root' '$bin' $line" 2>&1)"
    code=$?
    set -e
    text="${text//$root/<data>}"  # the two checkouts' paths in messages
    # A case that runs a scenario to its end prints its speed, a wall-clock figure.
    text="$(printf '%s' "$text" | sed -E 's/[0-9.]+ simulated s per wall s/<speed>/')"
    outputs+=("$code: $text")
  done
  if [ "${outputs[0]}" != "${outputs[1]}" ]; then
    echo "DIFFERS: ${case_file#tests/data/broken/}"
    diff <(printf '%s\n' "${outputs[0]}") <(printf '%s\n' "${outputs[1]}") | head -6 | sed 's/^/    /' || true
    corpus_differs=$((corpus_differs + 1))
    status=1
  fi
done < <(find tests/data/broken -type f -print0 | sort -z)

cases=$(find tests/data/broken -type f | wc -l)
echo "scenarios: $(ls scenarios/*.yaml | wc -l); broken inputs: $cases ($corpus_new only in the new checkout), differing: $corpus_differs"
[ $status -eq 0 ] && echo "outputs unchanged" || echo "outputs DIFFER"
exit $status
