#!/usr/bin/env bash
# Throughput of `solepath watch` against `solepath run-batch` on the same small sample soles
# (bench/README.md): N classic soles of 2000 triangles (each a different length, so a different
# file), the fast job of tests/pipeline/test_watch.cpp, 2 workers / 2 threads.
#   bench/watch_vs_batch.sh [--files N]      (default 500; SOLEPATH_BUILD_DIR as run_scaling.sh)
# Prints both wall times and the ratio run-batch / watch (>= 0.9 is the target of issue 19).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${SOLEPATH_BUILD_DIR:-$root/build}/solepath"
files=500
while [ $# -gt 0 ]; do
  case "$1" in
    --files) files="$2"; shift 2 ;;
    *) echo "usage: $0 [--files N]" >&2; exit 2 ;;
  esac
done

work="$(mktemp -d "${TMPDIR:-/tmp}/solepath-watch-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/soles" "$work/in" "$work/drop"
cat >"$work/job.yaml" <<'EOF'
robot: paper2014
orient:
  up: "+z"
  toe: "+x"
resample:
  points: 60
frames:
  spin: fixed
cell:
  part_pose: [300, 0, 200, 90, 0, 0]
EOF
for ((i = 0; i < files; i++)); do
  # 200.0 to 299.9 mm in 0.2 mm steps, then again with more triangles: all different files.
  length=$((200 + (i % 500) / 5)).$(( (i % 5) * 2 ))
  tri=$((2000 + 100 * (i / 500)))
  "$bin" sample --shape classic --triangles "$tri" --length-mm "$length" -o "$work/soles/s$i.stl" >/dev/null 2>&1
  rm -f "$work/soles/s$i.rim.csv"
done
n_unique=$(sha256sum "$work"/soles/*.stl | cut -c1-64 | sort -u | wc -l)
echo "files: $files ($n_unique different)"

now() { date +%s.%N; }
shopt -s nullglob

t0=$(now)
"$bin" run-batch "$work/soles" -c "$work/job.yaml" -o "$work/batch" --threads 2 >/dev/null 2>&1 || true
t1=$(now)
batch_s=$(echo "$t1 - $t0" | bc)

cp "$work"/soles/*.stl "$work/drop/"
"$bin" watch "$work/in" -c "$work/job.yaml" -o "$work/watch" --workers 2 --settle-s 0 2>/dev/null &
pid=$!
sleep 0.5
t0=$(now)
mv "$work"/drop/*.stl "$work/in/"   # one rename each, as a scanner's software would
while :; do
  # A glob, not find: no process per poll to take CPU from the workers.
  ended_files=("$work"/in/done/*.stl "$work"/in/failed/*.stl)
  ended=${#ended_files[@]}
  [ "$ended" -ge "$files" ] && break
  sleep 0.1
done
t1=$(now)
kill -TERM "$pid"
wait "$pid" || true
watch_s=$(echo "$t1 - $t0" | bc)
echo "run-batch --threads 2: ${batch_s} s"
echo "watch --workers 2:     ${watch_s} s"
echo "ratio (run-batch time / watch time; >= 0.9 wanted): $(echo "scale=3; $batch_s / $watch_s" | bc)"
