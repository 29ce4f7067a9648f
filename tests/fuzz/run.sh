#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/CMakeLists.txt) in build-fuzz/ with clang, makes the
# seed corpus from solepath's own samples and outputs, and runs each target.
#   tests/fuzz/run.sh [SECONDS_PER_TARGET] [TARGET...]     (default 300 s, every target)
# Findings (crash-*, timeout-*, oom-* inputs) land in build-fuzz/findings/TARGET/; keep each one
# as a regression input in tests/bad_inputs/regressions/ (see cases.txt there). The corpus
# grown by a run stays in build-fuzz/corpus/TARGET/ for the next. docs/safety.md, "Fuzzing".
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${SOLEPATH_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-300}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_native_readers fuzz_import fuzz_scan fuzz_config fuzz_robot fuzz_dump_readers)

note() { printf 'fuzz: %s\n' "$*" >&2; }
command -v clang++ >/dev/null || { note "clang++ is needed (apt-get install clang)"; exit 1; }

# Coverage instrumentation and the sanitizers for everything solepath compiles; libFuzzer's main()
# only for the targets (their CMakeLists adds -fsanitize=fuzzer).
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g"
link="-fsanitize=address,undefined"
source_dir="$root"
if ! grep -q 'tests/fuzz' "$root/CMakeLists.txt"; then
  # Until the top CMakeLists adds the fuzz folder, a wrapper project adds both.
  source_dir="$build/wrapper"
  mkdir -p "$source_dir"
  cat >"$source_dir/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.25)
project(solepath_fuzz_wrapper LANGUAGES C CXX)
add_subdirectory("$root" solepath)
add_subdirectory("$root/tests/fuzz" fuzz)
EOF
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  mkdir -p "$build"
  CC=clang CXX=clang++ cmake -S "$source_dir" -B "$build" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSOLEPATH_FUZZ=ON -DBUILD_TESTING=OFF \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link" >"$build/configure.log" 2>&1 || {
    note "configure failed; see $build/configure.log"; tail -n 20 "$build/configure.log" >&2; exit 1; }
fi
note "building ${targets[*]} and solepath in $build"
ninja -C "$build" -j 2 "${targets[@]}" solepath >"$build/fuzz-build.log" 2>&1 || {
  note "build failed; see $build/fuzz-build.log"; grep -E 'error' "$build/fuzz-build.log" | tail -n 20 >&2; exit 1; }
solepath_exe="$(find "$build" -maxdepth 2 -name solepath -type f -perm -u+x | head -n 1)"

# ---- seed corpus: our own samples and what solepath writes ----------------------------------
seeds="$build/seeds"
if [ ! -d "$seeds" ]; then
  # Made under a temporary name and renamed when complete, so a failed attempt is not reused.
  final_seeds="$seeds"
  seeds="$build/seeds.partial"
  rm -rf "$seeds"
  mkdir -p "$seeds"/{config,robot,mesh,native,dump,scan}
  work="$build/seed-work"
  mkdir -p "$work"
  # Meshes: a small procedural sole as binary STL, and the run's own PLY dumps; hand-written
  # ASCII STL, ASCII PLY, OBJ and OFF tetrahedra. The first byte of each seed selects the
  # reader (see each target), so seeds are written once per selector that fits them.
  ASAN_OPTIONS=detect_leaks=0 "$solepath_exe" sample --shape classic --triangles 1000 -o "$work/s.stl" >/dev/null
  printf 'robot: paper2014\norient: {up: "+z", toe: "+x"}\nresample: {spacing_mm: 8}\nframes: {spin: fixed}\ncell: {part_pose: [300, 0, 200, 90, 0, 0]}\n' >"$work/job.yaml"
  ASAN_OPTIONS=detect_leaks=0 "$solepath_exe" run "$work/s.stl" -c "$work/job.yaml" -o "$work/out" --dump >/dev/null 2>&1 || true
  printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 100 0 0\nvertex 0 100 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 100 0\nvertex 0 0 100\nendloop\nendfacet\nendsolid t\n' >"$work/t.stl"
  printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n100 0 0\n0 100 0\n0 0 100\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$work/t.ply"
  printf 'v 0 0 0\nv 100 0 0\nv 0 100 0\nv 0 0 100\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' >"$work/t.obj"
  printf 'OFF\n4 4 0\n0 0 0\n100 0 0\n0 100 0\n0 0 100\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$work/t.off"
  # seed FOLDER SELECTOR FILE: the file's folder is part of the name (the golden jobs are all job.yaml).
  seed() {
    { printf "\\x$(printf %02x "$2")"; cat "$3"; } \
      >"$seeds/$1/$(basename "$(dirname "$3")")-$(basename "$3").$2"
  }
  # fuzz_native_readers: 0 = STL, 1 = PLY.
  for f in "$work/s.stl" "$work/t.stl"; do seed native 0 "$f"; done
  for f in "$work/t.ply" "$work/out/debug/01_import/mesh.ply"; do [ -f "$f" ] && seed native 1 "$f"; done
  # fuzz_import: (index of the format) + 8 x (units: 0 auto, 1 mm); formats stl, ply, stl
  # (assimp), ply (assimp), obj, off, glb, 3mf.
  for f in "$work/s.stl" "$work/t.stl"; do seed mesh 0 "$f"; seed mesh 2 "$f"; seed mesh 10 "$f"; done
  for f in "$work/t.ply" "$work/out/debug/01_import/mesh.ply"; do
    [ -f "$f" ] && { seed mesh 1 "$f"; seed mesh 3 "$f"; seed mesh 9 "$f"; }
  done
  seed mesh 4 "$work/t.obj"; seed mesh 12 "$work/t.obj"
  seed mesh 5 "$work/t.off"; seed mesh 13 "$work/t.off"
  # The same tetrahedron as GLB (glTF 2.0 binary: header, JSON chunk, BIN chunk) and as 3MF (a
  # ZIP of the OPC parts and 3D/3dmodel.model), written by python3 when it is there.
  if command -v python3 >/dev/null; then
    python3 - "$work" <<'PY'
import json, struct, sys, zipfile
work = sys.argv[1]
xyz = [(0, 0, 0), (100, 0, 0), (0, 100, 0), (0, 0, 100)]
tris = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
binary = b"".join(struct.pack("<3f", *p) for p in xyz) + b"".join(struct.pack("<3H", *t) for t in tris)
gltf = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 24}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [0, 0, 0], "max": [100, 100, 100]},
                      {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
text = json.dumps(gltf).encode()
text += b" " * (-len(text) % 4)
chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
open(work + "/t.glb", "wb").write(struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks)
model = ('<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" '
         'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources>'
         '<object id="1" type="model"><mesh><vertices>'
         + "".join('<vertex x="%g" y="%g" z="%g"/>' % p for p in xyz) + '</vertices><triangles>'
         + "".join('<triangle v1="%d" v2="%d" v3="%d"/>' % t for t in tris)
         + '</triangles></mesh></object></resources><build><item objectid="1"/></build></model>')
with zipfile.ZipFile(work + "/t.3mf", "w") as z:
    z.writestr("[Content_Types].xml", '<?xml version="1.0" encoding="UTF-8"?><Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types"><Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/><Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>')
    z.writestr("_rels/.rels", '<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>')
    z.writestr("3D/3dmodel.model", model)
PY
    seed mesh 6 "$work/t.glb"; seed mesh 14 "$work/t.glb"
    seed mesh 7 "$work/t.3mf"; seed mesh 15 "$work/t.3mf"
  fi
  # fuzz_scan: 0 = PCD, 1 = PLY, 2 = XYZ, 3 = CSV (+ 4 for units mm): small synthetic scans
  # (sample --scan, about a thousand points) in each format, and one with normals.
  for f in scan.pcd scan.ply scan.xyz; do
    ASAN_OPTIONS=detect_leaks=0 "$solepath_exe" sample --shape classic --scan --density 0.02 \
      --table-mm 10 -o "$work/$f" >/dev/null 2>&1 || true
  done
  ASAN_OPTIONS=detect_leaks=0 "$solepath_exe" sample --shape classic --scan --density 0.02 \
    --table-mm 0 --normals -o "$work/normals.pcd" >/dev/null 2>&1 || true
  [ -f "$work/scan.pcd" ] && { seed scan 0 "$work/scan.pcd"; seed scan 4 "$work/scan.pcd"; }
  [ -f "$work/normals.pcd" ] && seed scan 0 "$work/normals.pcd"
  [ -f "$work/scan.ply" ] && { seed scan 1 "$work/scan.ply"; seed scan 5 "$work/scan.ply"; }
  [ -f "$work/scan.xyz" ] && { seed scan 2 "$work/scan.xyz"; seed scan 3 "$work/scan.xyz"; }
  # fuzz_config: 0 = YAML, 1 = JSON, 2 = --set lines.
  for f in "$root"/samples/*.yaml "$root"/tests/golden/*/job.yaml "$work/job.yaml"; do
    seed config 0 "$f"
  done
  [ -f "$work/out/config.effective.json" ] && seed config 1 "$work/out/config.effective.json"
  printf 'resample.spacing_mm=3\nframes.lead_deg=5\ncell.part_pose=[300, 0, 200, 90, 0, 0]\nexport.formats=[krl, rapid]\n' >"$work/sets.txt"
  seed config 2 "$work/sets.txt"
  # fuzz_robot: the presets as they are.
  cp "$root"/kinematics/robots/*.yaml "$seeds/robot/"
  # fuzz_dump_readers: 0 = CSV, 1 = PLY.
  for f in "$work"/out/path.csv "$work"/out/trajectory.csv "$work"/out/debug/06_ik/joints.csv; do
    [ -f "$f" ] && seed dump 0 "$f"
  done
  for f in "$work"/out/debug/04_resample/path.ply "$work"/out/debug/03_extract_rim/rim.ply; do
    [ -f "$f" ] && seed dump 1 "$f"
  done
  mv "$seeds" "$final_seeds"
  seeds="$final_seeds"
fi

# ---- runs ---------------------------------------------------------------------------------
declare -A seed_dir=([fuzz_native_readers]=native [fuzz_import]=mesh [fuzz_scan]=scan [fuzz_config]=config
                     [fuzz_robot]=robot [fuzz_dump_readers]=dump)
summary="$build/fuzz-summary.txt"
: >"$summary"
for target in "${targets[@]}"; do
  corpus="$build/corpus/$target"
  findings="$build/findings/$target"
  mkdir -p "$corpus" "$findings"
  note "$target for $seconds s"
  # -timeout: an input taking more than 10 s is a finding (no input may make solepath read for
  # more than a few seconds); -rss_limit_mb: nor allocate without bound.
  # Leaks count as findings too, but for the third-party ones listed in lsan.supp.
  ASAN_OPTIONS="halt_on_error=1:detect_leaks=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0" \
    "$build/fuzz/$target" "$corpus" "$seeds/${seed_dir[$target]}" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$findings/" -print_final_stats=1 >"$build/$target.log" 2>&1 || true
  {
    printf '%s: ' "$target"
    grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$build/$target.log" | tail -n 1 | tr -s ' ' | cut -c1-160
    grep -E 'stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb' "$build/$target.log" | tr '\n' ' '
    printf '\n  findings: %s\n' "$(ls "$findings" | wc -l)"
  } >>"$summary"
done
cat "$summary"
