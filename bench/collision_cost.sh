#!/usr/bin/env bash
# What the whole-arm collision check costs on the paper case (issue 18: at most 30 ms): the
# export stage's time (report.json timings_ms.export) with the paper2014 preset, beside the same
# run with a copy of the preset that has no collision model (so the gate skips that check and
# does everything else), alternated, median of N runs each.
#   bench/collision_cost.sh [--runs N]      (default 7; SOLEPATH_BUILD_DIR as run_scaling.sh)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${SOLEPATH_BUILD_DIR:-$root/build}/solepath"
runs=7
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    *) echo "usage: $0 [--runs N]" >&2; exit 2 ;;
  esac
done

work="$(mktemp -d "${TMPDIR:-/tmp}/solepath-collision-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# The preset without its collision block (and home): everything from the block's first comment on.
sed '/^# Collision model for the whole-arm check/,$d' "$root/kinematics/robots/paper2014.yaml" \
  >"$work/paper2014_no_collision.yaml"

export_ms() {  # robot, output folder
  "$bin" run "$root/samples/paper_sole.stl" -c "$root/samples/paper.yaml" --robot "$1" -o "$2" \
    >/dev/null 2>&1
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["timings_ms"]["export"])' "$2/report.json"
}

with=() without=()
for ((k = 0; k < runs; k++)); do
  with+=("$(export_ms paper2014 "$work/with")")
  without+=("$(export_ms "$work/paper2014_no_collision.yaml" "$work/without")")
done
python3 - "${with[*]}" "${without[*]}" <<'PY'
import statistics, sys
w = [float(x) for x in sys.argv[1].split()]
o = [float(x) for x in sys.argv[2].split()]
mw, mo = statistics.median(w), statistics.median(o)
print(f"export with the collision check:    median {mw:.1f} ms  ({', '.join(f'{x:.1f}' for x in w)})")
print(f"export without (same robot, no model): median {mo:.1f} ms  ({', '.join(f'{x:.1f}' for x in o)})")
print(f"the collision check: {mw - mo:.1f} ms (target <= 30)")
PY
