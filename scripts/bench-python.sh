#!/usr/bin/env bash
# The Python front end's overhead (issue 31): one passage of the reference from
# Python (simchair.simulate) against the same passage from C++ (`simchair
# simulate`), whole process, N runs each alternating, with /usr/bin/time:
# LC6 at 0.2 m/s over 64 entry-swing phases (the worst case over 64 passages
# entering at 64 phases of the free swing, ~5 s of CPU: the interpreter's and
# NumPy's start, ~0.15 s of CPU, printed first, is a fixed cost beside it),
# on the reference tables (tests/dynamics/reference_tables). The CLI
# also writes timeseries.csv (every 10 ms) and summary.json; Python keeps every
# sample in memory. Then the passage alone in one Python process, REPEAT times
# (time.perf_counter around simchair.simulate), against the CLI's own
# compute_time_s in summary.json.
# Usage: scripts/bench-python.sh [N] [REPEAT]   (results go in docs/python.md)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/bench-common.sh
require_built build simchair
ls build/python/simchair/_simchair*.so >/dev/null || { echo "missing the module: cmake --build build --target _simchair" >&2; exit 1; }
n="${1:-3}"
repeat="${2:-3}"
bin=./build/simchair
file=data/reference/saloberkopf-like.toml
tables=tests/dynamics/reference_tables
python=/usr/bin/python3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
passage=(--load-case 6 --speed 0.2 --entry-swing-phases 64)
export PYTHONPATH=$PWD/build/python
py_passage="import simchair; i = simchair.Installation.load('$file'); \
p = simchair.simulate(i, 6, 0.2, tables='$tables', entry_swing_phases=64); assert len(p.t) > 1000"
echo "$($bin --version) on $(nproc) cores, $(date -u +%Y-%m-%d); load average $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -f "%e %U %S" -o "$out/start" $python -c "import numpy, simchair"
echo "python3 -c 'import numpy, simchair': $(cat "$out/start") (wall user sys, s)"
for i in $(seq 1 "$n"); do
  /usr/bin/time -f "%e %U %S" -o "$out/cli.$i" $bin --quiet simulate "$file" "${passage[@]}" --tables "$tables" \
    --no-plot --out "$out/cli"
  /usr/bin/time -f "%e %U %S" -o "$out/py.$i" $python -c "$py_passage"
  printf 'run %d: C++ %s | Python %s   (wall user sys, s)\n' "$i" "$(cat "$out/cli.$i")" "$(cat "$out/py.$i")"
done
median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
for what in cli py; do
  wall=$(cat "$out/$what".* | cut -d' ' -f1 | median)
  cpu=$(cat "$out/$what".* | awk '{print $2 + $3}' | median)
  echo "$what median: wall $wall s, CPU (user+sys) $cpu s"
  eval "${what}_wall=$wall ${what}_cpu=$cpu"
done
awk "BEGIN{printf \"Python / C++: wall %+.1f %%, CPU %+.1f %%\n\", 100 * ($py_wall / $cli_wall - 1), 100 * ($py_cpu / $cli_cpu - 1)}"
echo "the passage alone ($repeat times in one process; the CLI's summary.json compute_time_s $(grep -o '"compute_time_s": [0-9.e+-]*' "$out/cli/summary.json" | cut -d' ' -f2) s):"
$python - <<PY
import time, statistics, simchair
i = simchair.Installation.load("$file")
times = []
for _ in range($repeat):
    t = time.perf_counter()
    p = simchair.simulate(i, 6, 0.2, tables="$tables", entry_swing_phases=64)
    times.append(time.perf_counter() - t)
print("  Python simulate(): median %.3f s (min %.3f), compute_time_s %.3f s" %
      (statistics.median(times), min(times), p.summary["integrator"]["compute_time_s"]))
PY
