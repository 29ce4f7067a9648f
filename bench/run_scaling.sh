#!/usr/bin/env bash
# End-to-end scaling benchmark (issue 9): procedural soles of about 10k, 100k, 1M and 4M
# triangles (binary STL from `solepath sample --shape classic`), the whole pipeline on each
# (`solepath run FILE -c bench/scaling.yaml`: all four program formats, no dumps), several runs,
# medians; assimp loading and welding the same file (bench/assimp_load.cpp,
# aiProcess_JoinIdenticalVertices) is timed in the same run, interleaved with ours, as the
# baseline. Prints one table and the targets as ratios. Not part of `./solepath test`.
#
#   bench/run_scaling.sh [--runs N] [--sizes "10000 100000 1000000 4000000"] [--job FILE]
#                        [--keep DIR]
#
# Binaries: $SOLEPATH_BUILD_DIR (default build/) must hold solepath and bench/assimp_load; when
# assimp_load is missing the script configures that tree with -DSOLEPATH_BUILD_BENCH=ON and
# builds both. Wall times come from bash's EPOCHREALTIME around each process (start-up
# included); peak memory is /usr/bin/time -v's "Maximum resident set size".
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SOLEPATH_BUILD_DIR:-$root/build}"
runs=5
sizes="10000 100000 1000000 4000000"
job="$root/bench/scaling.yaml"
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    --job) job="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "run_scaling.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$runs" in ''|*[!0-9]*|0) echo "run_scaling.sh: --runs must be a positive integer" >&2; exit 2 ;; esac
for n in $sizes; do
  case "$n" in ''|*[!0-9]*) echo "run_scaling.sh: --sizes must be triangle counts, got '$n'" >&2; exit 2 ;; esac
done
[ -f "$job" ] || { echo "run_scaling.sh: job file $job not found" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "run_scaling.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 3; }
command -v python3 >/dev/null || { echo "run_scaling.sh: python3 is missing" >&2; exit 3; }

solepath="$build/solepath"
baseline="$build/bench/assimp_load"
if [ ! -x "$baseline" ] || [ ! -x "$solepath" ]; then
  echo "run_scaling.sh: building solepath and assimp_load in $build" >&2
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSOLEPATH_BUILD_BENCH=ON >&2
  cmake --build "$build" --target solepath assimp_load >&2
fi

if [ -n "$keep" ]; then
  work="$keep"
  mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi

# Milliseconds of wall time of one command; its stdout and stderr go to files.
timed() {  # timed OUT_PREFIX command...
  local prefix="$1"; shift
  local t0 t1
  t0=$EPOCHREALTIME
  /usr/bin/time -v -o "$prefix.time" "$@" >"$prefix.stdout" 2>"$prefix.stderr" || {
    echo "run_scaling.sh: failed: $* (see $prefix.stderr)" >&2; tail -n 3 "$prefix.stderr" >&2; exit 4; }
  t1=$EPOCHREALTIME
  python3 -c "print(round(($t1 - $t0) * 1000, 1))" >"$prefix.wall"
}

for n in $sizes; do
  sole="$work/sole_$n.stl"
  [ -f "$sole" ] || "$solepath" sample --shape classic --triangles "$n" -o "$sole" >/dev/null
  # One run first so the file is in the page cache for both programs.
  "$solepath" run "$sole" -c "$job" -o "$work/out_$n" >/dev/null 2>&1 || {
    echo "run_scaling.sh: solepath run failed on $sole" >&2; exit 4; }
  for r in $(seq 1 "$runs"); do
    echo "run_scaling.sh: $n triangles, run $r of $runs" >&2
    timed "$work/solepath_${n}_$r" "$solepath" run "$sole" -c "$job" -o "$work/out_$n"
    cp "$work/out_$n/report.json" "$work/report_${n}_$r.json"
    timed "$work/assimp_${n}_$r" "$baseline" "$sole"
  done
done

# shellcheck disable=SC2086  # one argument per size
python3 - "$work" "$runs" $sizes <<'PY'
import json, os, re, statistics, sys
work, runs, sizes = sys.argv[1], int(sys.argv[2]), [int(s) for s in sys.argv[3:]]
stages = ["import", "orient", "extract_rim", "resample", "frames", "ik", "trajectory",
          "simulate", "export"]

def peak_mb(path):
    text = open(path).read()
    return int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1)) * 1024 / 1e6

def wall(path):
    return float(open(path).read())

rows = []
for n in sizes:
    med = statistics.median
    reports = [json.load(open(f"{work}/report_{n}_{r}.json")) for r in range(1, runs + 1)]
    row = {"n": n, "triangles": reports[0]["input"]["triangles"],
           "mb": os.path.getsize(f"{work}/sole_{n}.stl") / 1e6}
    for s in stages + ["total"]:
        row[s] = med(rep["timings_ms"][s] for rep in reports)
    row["wall"] = med(wall(f"{work}/solepath_{n}_{r}.wall") for r in range(1, runs + 1))
    row["peak"] = med(peak_mb(f"{work}/solepath_{n}_{r}.time") for r in range(1, runs + 1))
    row["assimp"] = med(wall(f"{work}/assimp_{n}_{r}.wall") for r in range(1, runs + 1))
    row["assimp_peak"] = med(peak_mb(f"{work}/assimp_{n}_{r}.time") for r in range(1, runs + 1))
    rows.append(row)

head = ["triangles", "file MB"] + [s + " ms" for s in stages] + [
    "total wall ms", "peak MB", "peak/file", "assimp ms", "wall/assimp"]
print(f"medians of {runs} runs; times in ms; 'total wall' is the whole process, start-up included")
print("| " + " | ".join(head) + " |")
print("|" + "---|" * len(head))
for r in rows:
    cells = [f"{r['triangles']:,}", f"{r['mb']:.1f}"] + [f"{r[s]:.1f}" for s in stages] + [
        f"{r['wall']:.0f}", f"{r['peak']:.0f}", f"{r['peak'] / r['mb']:.2f}",
        f"{r['assimp']:.0f}", f"{r['wall'] / r['assimp']:.2f}"]
    print("| " + " | ".join(cells) + " |")

print()
print("targets (issue 9, issue 4):")
def check(name, value, limit, unit=""):
    ok = value <= limit
    print(f"  {'ok  ' if ok else 'FAIL'} {name}: {value:.3g}{unit} (target <= {limit:g}{unit})")
    return ok
ok = True
def nearest(n):
    return min(rows, key=lambda r: abs(r["triangles"] - n))
if any(abs(r["triangles"] - 1_000_000) < 50_000 for r in rows):
    m = nearest(1_000_000)
    ok &= check("1M: total wall / assimp load+weld", m["wall"] / m["assimp"], 0.5)
    ok &= check("1M: total wall", m["wall"] / 1000, 1.0, " s")
    ok &= check("1M: extract_rim + resample", (m["extract_rim"] + m["resample"]) / 1000, 0.3, " s")
# The program's own floor (code, libraries, presets: about 19 MB resident) dwarfs a small file,
# so the memory target is checked from 1M triangles (50 MB) up.
for r in rows:
    if r["triangles"] >= 950_000:
        ok &= check(f"{r['triangles']:,}: peak memory / file size", r["peak"] / r["mb"], 4.0)
small = [r for r in rows if abs(r["triangles"] - 10_000) < 1_000]
if small:
    ok &= check("10k: end to end", small[0]["wall"] / 1000, 0.2, " s")
lo = [r for r in rows if abs(r["triangles"] - 100_000) < 5_000]
hi = [r for r in rows if abs(r["triangles"] - 4_000_000) < 200_000]
if lo and hi:
    ok &= check("total wall 4M / 100k", hi[0]["wall"] / lo[0]["wall"], 50.0)
print("all targets met" if ok else "some targets missed")
PY
