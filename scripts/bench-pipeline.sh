#!/usr/bin/env bash
# Measures the full reference pipeline, whole process: cold (empty output
# directory) and warm (nothing changed, every stage reused), N times each;
# then the 30 passages alone (6 load cases x 5 speeds, issue 6): a rerun after
# a [simulation] key changed, which reruns the 30 simulate stages and the
# report and reuses the rest.
# Usage: scripts/bench-pipeline.sh [N]   (results go in docs/performance.md)
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-3}"
bin=./build/simchair
file=data/reference/saloberkopf-like.toml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
now() { date +%s.%N; }
echo "$($bin --version) on $(nproc) cores, $(date -u +%Y-%m-%d)"
for i in $(seq 1 "$n"); do
  rm -rf "$out/run"
  t0=$(now); $bin --quiet run "$file" --out "$out/run"; t1=$(now)
  $bin --quiet run "$file" --out "$out/run"; t2=$(now)
  printf 'run %d: cold %.2f s, warm %.3f s\n' "$i" "$(awk "BEGIN{print $t1 - $t0}")" "$(awk "BEGIN{print $t2 - $t1}")"
done
for stage in ring rubber fit-liner combine; do
  printf '  stage %-10s %s s (cold, from stage.json)\n' "$stage" \
    "$(grep -o '"elapsed_s": [0-9.e+-]*' "$out/run/$stage/stage.json" | cut -d' ' -f2)"
done

# The 30 passages: a copy of the reference with absolute pull-test paths and a
# [simulation] absolute_tolerance that differs in the 8th digit on every run.
sed "s#= \"\\(pull[^\"]*\\)\"#= \"$PWD/data/reference/\\1\"#" "$file" > "$out/base.toml"
# with_simulation KEYS: the base file with KEYS added to its [simulation] table.
with_simulation() { sed "s#^\\[simulation\\]\$#[simulation]\\n$1#" "$out/base.toml"; }
tolerance() { printf 'absolute_tolerance = 1.000000%de-10' "$1"; }
with_simulation "$(tolerance 0)" > "$out/sim.toml"
$bin --quiet run "$out/sim.toml" --out "$out/run"
for i in $(seq 1 "$n"); do
  with_simulation "$(tolerance "$i")" > "$out/sim.toml"
  t0=$(now); $bin --quiet run "$out/sim.toml" --out "$out/run"; t1=$(now)
  printf '30 passages (simulate stages + report) %d: %.3f s\n' "$i" "$(awk "BEGIN{print $t1 - $t0}")"
done

# The entry-swing envelope (issue 13): 6 load cases x 5 speeds x 16 entry
# phases = 480 passages, the same rerun of the simulate stages and the report.
for i in $(seq 1 "$n"); do
  with_simulation "$(tolerance "$((i + 10))")\\nentry_swing_phases = 16" |
    sed 's#^entry_swing_phases = 0 .*##' > "$out/sim.toml"
  t0=$(now); $bin --quiet run "$out/sim.toml" --out "$out/run"; t1=$(now)
  printf '480 passages (30 runs x 16 entry-swing phases) %d: %.3f s\n' "$i" "$(awk "BEGIN{print $t1 - $t0}")"
done
