#!/usr/bin/env bash
# Guide-ring k1 performance (docs/performance-ring.md), run by hand:
#   1. the whole `simchair ring` process on the reference installation (parse,
#      mesh, CHOLMOD factorisation, 93 unit loads, CSV + 2 VTU written), and
#      the same with --plot (+ the gnuplot SVG),
#   2. the same model in CalculiX `ccx`: U1 Timoshenko beams (not expanded, the
#      same DOFs as simchair) and B32R PIPE beams (expanded into bricks), each
#      with one *STEP per unit load (93 steps),
#   3. ring_bench: k1 time against the number of elements, mesh 1x .. 64x.
# Usage: scripts/bench-ring.sh [runs]   (BUILD_DIR defaults to build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
runs="${1:-10}"
simchair="$build/simchair"
bench="$build/bench/ring_bench"
. scripts/bench-common.sh
require_built "$build" simchair bench/ring_bench
require_ccx
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
reference=data/reference/saloberkopf-like.toml

# "best_wall median_wall median_cpu" in seconds of a command run $n times.
# Wall from the nanosecond clock around each run (a ring run is ~50 ms:
# /usr/bin/time's 10 ms steps would be 20 %); cpu = user + system of the
# process and the children it waited for (gnuplot), from /usr/bin/time (10 ms
# steps). With perf installed, mean_wall_perf adds perf stat's mean over $n
# runs (no wrapper process at all).
time_runs() {
  local n="$1"; shift
  local walls=() cpus=() t0 t1
  for ((i = 0; i < n; ++i)); do
    t0=$(date +%s%N)
    /usr/bin/time -o "$work/time.txt" -f "%U %S" "$@" >/dev/null 2>&1
    t1=$(date +%s%N)
    walls+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.4f", (b - a) / 1e9}')")
    cpus+=("$(awk '{print $1 + $2}' "$work/time.txt")")
  done
  local best median cpu
  best=$(printf '%s\n' "${walls[@]}" | sort -g | head -1)
  median=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  cpu=$(printf '%s\n' "${cpus[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  echo "$best $median $cpu"
}
mean_wall_perf() {
  local n="$1"; shift
  command -v perf >/dev/null || { echo "-"; return; }
  perf stat -r "$n" "$@" 2>&1 >/dev/null | awk '/seconds time elapsed/ {printf "%.4f", $1}'
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "ccx: $(dpkg-query -W -f='${Version}' calculix-ccx 2>/dev/null || echo unknown)"
"$bench" --write-calculix-inputs "$work" >/dev/null
ccx_runs=$(( runs < 3 ? runs : 3 ))

read -r s_best s_median s_cpu < <(time_runs "$runs" "$simchair" -q ring "$reference" --out "$work/out")
# The same with the picture: gnuplot is a separate process (~half the run).
read -r svg_best svg_median svg_cpu < <(time_runs "$runs" "$simchair" -q ring "$reference" --out "$work/out2" --plot)
read -r u1_best u1_median u1_cpu < <(cd "$work" && time_runs "$ccx_runs" ccx -i ring_u1)
read -r b32_best b32_median b32_cpu < <(cd "$work" && time_runs 1 ccx -i ring_b32r)

p_s=$(mean_wall_perf "$runs" "$simchair" -q ring "$reference" --out "$work/out3")
p_svg=$(mean_wall_perf "$runs" "$simchair" -q ring "$reference" --out "$work/out4" --plot)
p_u1=$(cd "$work" && mean_wall_perf "$ccx_runs" ccx -i ring_u1)
p_gnuplot=$(mean_wall_perf "$runs" gnuplot -e exit)

ratio() { echo "$1 / $2" | bc -l | xargs printf '%.0fx'; }
echo
echo "uptime: $(uptime)"
echo
echo "| run (reference, 93 unit loads) | best wall s | median wall s | median CPU s | ccx / simchair, wall | ccx / simchair, CPU |"
echo "| --- | --- | --- | --- | --- | --- |"
printf '| simchair ring, whole process: CSV + 2 VTU (%d runs) | %s | %s | %s | 1 | 1 |\n' "$runs" "$s_best" "$s_median" "$s_cpu"
printf '| simchair ring --plot, also the SVG (%d runs) | %s | %s | %s | 1 | 1 |\n' "$runs" "$svg_best" "$svg_median" "$svg_cpu"
printf '| ccx U1 beams (%d runs) | %s | %s | %s | %s / %s | %s / %s |\n' "$ccx_runs" "$u1_best" "$u1_median" "$u1_cpu" \
  "$(ratio "$u1_median" "$s_median")" "$(ratio "$u1_median" "$svg_median")" "$(ratio "$u1_cpu" "$s_cpu")" "$(ratio "$u1_cpu" "$svg_cpu")"
printf '| ccx B32R PIPE beams (1 run) | %s | %s | %s | %s / %s | %s / %s |\n' "$b32_best" "$b32_median" "$b32_cpu" \
  "$(ratio "$b32_median" "$s_median")" "$(ratio "$b32_median" "$svg_median")" "$(ratio "$b32_cpu" "$s_cpu")" "$(ratio "$b32_cpu" "$svg_cpu")"
echo "(ratios: against the default run / against --plot)"
if [ "$p_s" != "-" ]; then
  echo
  echo "perf stat, mean wall: simchair ring $p_s s, --plot $p_svg s, ccx U1 $p_u1 s:" \
    "$(ratio "$p_u1" "$p_s") / $(ratio "$p_u1" "$p_svg"); gnuplot's own start and exit ('gnuplot -e exit') $p_gnuplot s"
fi
echo
echo "k1 computation against mesh refinement (ring_bench):"
"$bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_format=console \
  --benchmark_out="$work/scaling.csv" --benchmark_out_format=csv 2>/dev/null | grep -E "median|Benchmark|---"
# "elements cpu_s" per refinement, from the medians (csv: name,iterations,
# real_time,cpu_time,time_unit,...,dofs,elements at the end of the header).
awk -F, '/^"BM_GuideRingK1\/[0-9]+_median"/ {print $NF, $4 / 1000}' "$work/scaling.csv" > "$work/scaling.txt"
if command -v gnuplot >/dev/null && [ -s "$work/scaling.txt" ]; then
  read -r e1 t1 < "$work/scaling.txt"
  gnuplot <<GP
set terminal svg size 720,480 dynamic font "sans,12"
set output "docs/performance-ring-elements.svg.tmp"
set title "Guide ring k1 (31 load points, 93 unit loads) against mesh refinement 1x .. 64x"
set logscale xy
set xlabel "frame elements"
set ylabel "CPU time of ComputeGuideRingStiffness [s]"
set grid
set key top left
plot "$work/scaling.txt" using 1:2 with linespoints lw 2 pt 7 title "simchair (ring\\_bench, median of 3)", \
     $t1 * x / $e1 with lines dt 2 lc rgb "gray40" title "slope 1 (linear in elements)"
GP
  mv docs/performance-ring-elements.svg.tmp docs/performance-ring-elements.svg
  echo "wrote docs/performance-ring-elements.svg"
fi
