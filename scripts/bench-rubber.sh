#!/usr/bin/env bash
# Hand-run benchmark of the rubber contact curves (docs/performance-rubber.md):
#   1. the whole `simchair rubber` process (both curves: the insert and the
#      cushion at its three offsets, friction 0.5, CSV + VTU + SVG) on the
#      reference installation with the meshes and depth of the CalculiX peer
#      test (tests/peers/rubber_*_calculix_peer_test.cpp: 30 % depth in 10
#      increments, insert contact size t/6 elsewhere t/3, cushion t/6 and t/2 (the peer test's
#      cushion now uses t/4);
#      ccx does not reach the stage's default 40 % depth), and the same with
#      friction 0 (copies of the file in the work directory);
#   2. CalculiX `ccx` on the same meshes and increments (fe/calculix_rubber_model.h,
#      inputs from `rubber_bench --write-calculix-inputs`), with and without
#      friction, each model timed on its own, a model that fails marked FAILED;
#   3. time against mesh size: rubber_bench (simchair, frictionless insert to
#      20 % depth in 4 increments, contact size thickness/N, N = 6, 12, 24)
#      and ccx on the same three meshes; a log-log SVG of both into
#      docs/performance-rubber-mesh.svg when gnuplot is there.
# Usage: scripts/bench-rubber.sh [BUILD_DIR]   (a Release build; default build)
#   PARTS="simchair ccx mesh"  which parts to run (default all three; mesh-simchair
#                              and mesh-ccx run half of "mesh");
#   RESULTS=DIR                keep the timings there (mesh_simchair.txt,
#                              mesh_ccx.txt) so that parts can be run at
#                              different times and the plot drawn from both;
#   CCX_TIMEOUT=s              per ccx model (default 1800);
#   CCX_SKIP=REGEX             ccx models (file names without .inp) not run,
#                              e.g. the frictional cushions, on which ccx
#                              fails (docs/rubber-model.md, "CalculiX peer").
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
simchair="$build/simchair"
bench="$build/bench/rubber_bench"
. scripts/bench-common.sh
require_built "$build" simchair bench/rubber_bench
require_ccx
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
reference=data/reference/saloberkopf-like.toml
ccx_timeout="${CCX_TIMEOUT:-1800}"
parts="${PARTS:-simchair ccx mesh}"
results="${RESULTS:-$work}"
mkdir -p "$results"
has() { [[ " $parts " == *" $1 "* ]]; }

# "wall cpu status" of one run; cpu = user + system incl. waited-for children.
time_run() {
  local status=0
  /usr/bin/time -o "$work/time.txt" -f "%e %U %S" "$@" >"$work/run.log" 2>&1 || status=$?
  tail -1 "$work/time.txt" | awk -v s="$status" '{printf "%s %.2f %s\n", $1, $2 + $3, s}'  # after "Command exited ..."
}
# ccx on DIR/NAME.inp; prints "wall cpu status" (status 0 only when the job
# finished and printed the indenter force at the end of the step, time 1).
time_ccx() {
  local name="$1" status
  read -r wall cpu status < <(cd "$work/ccx" && time_run timeout "$ccx_timeout" ccx -i "$name")
  local reached
  reached=$(grep "total force.*INDENTER and time" "$work/ccx/$name.dat" 2>/dev/null | tail -1 | awk '{print $NF}')
  if [ "$status" != 0 ] || ! grep -q "INDENTER and time  0.1000000E+01" "$work/ccx/$name.dat" 2>/dev/null; then
    status="FAILED(step time ${reached:-0})"
  fi
  echo "$wall $cpu $status"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "ccx: $(dpkg-query -W -f='${Version}' calculix-ccx 2>/dev/null || echo unknown), OMP_NUM_THREADS=${OMP_NUM_THREADS:-unset}"
echo "simchair: $(git log -1 --format='%h %s' 2>/dev/null || echo unknown)"
echo "uptime: $(uptime)"
mkdir -p "$work/ccx"
cp "$reference" "$work/peer.toml"
ln -s "$PWD/data/reference/pulltest" "$work/pulltest"  # its paths are relative to the file
cat >> "$work/peer.toml" <<TOML

[hold_down_ring.model]
contact_element_size = 0.0041666666667
element_size = 0.0083333333333
max_depth_fraction = 0.30
depth_increments = 10

[guide_ring.cushion.model]
contact_element_size = 0.0033333333333
element_size = 0.010
max_depth_fraction = 0.30
depth_increments = 10
TOML
reference="$work/peer.toml"
"$bench" --write-calculix-inputs "$work/ccx" "$reference"
sed -E 's/^(friction *= *)[0-9.eE+-]+/\10.0/' "$reference" > "$work/frictionless.toml"
grep -q '^friction = 0.0' "$work/frictionless.toml" || { echo "could not write the frictionless copy" >&2; exit 1; }

echo
echo "## Both reference curves (insert + cushion at 3 offsets)"
echo
echo "| run | wall s | CPU s | status |"
echo "| --- | --- | --- | --- |"
if has simchair; then
read -r w c s < <(time_run "$simchair" -q rubber "$reference" --out "$work/out")
echo "| simchair rubber, friction 0.5, whole process | $w | $c | $s |"
read -r w c s < <(time_run "$simchair" -q rubber "$work/frictionless.toml" --out "$work/out0")
echo "| simchair rubber, friction 0, whole process | $w | $c | $s |"
fi
if has ccx; then
for suffix in _frictionless ""; do
  tw=0; tc=0
  for inp in "$work"/ccx/hold_down_insert.inp "$work"/ccx/guide_ring_cushion_offset_?.inp; do
    name="$(basename "$inp" .inp)$suffix"
    if [ -n "${CCX_SKIP:-}" ] && [[ "$name" =~ $CCX_SKIP ]]; then echo "| ccx $name | - | - | skipped (CCX_SKIP) |"; continue; fi
    read -r w c s < <(time_ccx "$name")
    echo "| ccx $name | $w | $c | $s |"
    tw=$(echo "$tw + $w" | bc -l); tc=$(echo "$tc + $c" | bc -l)
  done
  echo "| ccx, sum of the four models${suffix:+ (frictionless)} | $tw | $tc | |"
done
fi

echo
echo "## Time against mesh size (frictionless insert, 20 % depth, 4 increments)"
echo
# "mesh" = both, or "mesh-simchair" / "mesh-ccx" alone (into RESULTS).
mesh_s=false; mesh_c=false
if has mesh || has mesh-simchair; then mesh_s=true; fi
if has mesh || has mesh-ccx; then mesh_c=true; fi
if $mesh_s || $mesh_c; then
if $mesh_s; then
  "$bench" --benchmark_format=csv 2>/dev/null | grep '^"BM_' > "$work/bench.csv" || true
  : > "$results/mesh_simchair.txt"
fi
if $mesh_c; then : > "$results/mesh_ccx.txt"; fi
echo "| N | elements | simchair CPU s | simchair wall s | ccx CPU s | ccx wall s | ccx status |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
while read -r n elements; do
  s_wall=-; s_cpu=-; w=-; c=-; s=-
  if $mesh_s; then
    # csv: name,iterations,real_time,cpu_time,time_unit,...
    line=$(grep "BM_HoldDownInsertCurve/$n/" "$work/bench.csv" | head -1)
    s_wall=$(echo "$line" | awk -F, '{printf "%.3f", $3 / 1000}')
    s_cpu=$(echo "$line" | awk -F, '{printf "%.3f", $4 / 1000}')
    echo "$elements $s_cpu $s_wall" >> "$results/mesh_simchair.txt"
  fi
  if $mesh_c; then
    read -r w c s < <(time_ccx "insert_N$n")
    echo "$elements $c $w $s" >> "$results/mesh_ccx.txt"
  fi
  echo "| $n | $elements | $s_cpu | $s_wall | $c | $w | $s |"
done < "$work/ccx/insert_sizes.txt"
fi

if command -v gnuplot >/dev/null && [ -s "$results/mesh_simchair.txt" ] && [ -s "$results/mesh_ccx.txt" ]; then
  gnuplot <<GP
set terminal svg size 720,480 dynamic font "sans,12"
set output "docs/performance-rubber-mesh.svg"
set title "Frictionless insert curve (20 % depth, 4 increments) against mesh size"
set logscale xy
set xlabel "6-node triangles"
set ylabel "CPU time [s]"
set grid
set key top left
plot "$results/mesh_simchair.txt" using 1:2 with linespoints lw 2 title "simchair (rubber\\\\_bench)", \
     "$results/mesh_ccx.txt" using 1:2 with linespoints lw 2 title "CalculiX ccx 2.20, same mesh (CPE6)"
GP
  echo
  echo "wrote docs/performance-rubber-mesh.svg"
fi
