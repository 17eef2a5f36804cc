#!/usr/bin/env bash
# Mesh convergence of both reference rubber curves (docs/rubber-model.md,
# "Mesh convergence"): runs `simchair rubber` on the reference installation with
# the default mesh and with element sizes divided by 2 and 3 (body and contact
# zone alike), and prints the insert force and the cushion F_res (every offset)
# at 30 % of the rubber thickness (reached in 10 increments, friction 0.5 as in
# the reference), with their differences to the finest mesh.
# Usage: scripts/rubber-mesh-study.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
build="${1:-build}"
out="${2:-$(mktemp -d)}"
src="$(cd "$(dirname "$0")/.." && pwd)"
ref="$src/data/reference/saloberkopf-like.toml"
# Defaults (core/installation.cpp): element_size = thickness / 4,
# contact_element_size = thickness / 10; insert 25 mm, cushion 20 mm thick.
for refine in 1 2 3; do
  dir="$out/refine-$refine"
  mkdir -p "$dir"
  python3 - "$ref" "$dir/installation.toml" "$refine" "$src/data/reference" <<'PY'
import sys
src, dst, k, refdir = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
t = open(src).read()
t = t.replace('"pulltest/', '"' + refdir + '/pulltest/')
# To 30 % depth in 10 increments (the default's step is 4 % in 10): the
# comparison depth is an increment, no interpolation between depths.
def keys(th): return ('element_size = %.6g\ncontact_element_size = %.6g\nmax_depth_fraction = 0.3\n'
                      % (th / 4 / k, th / 10 / k))
# The insert's keys go into the reference's own [hold_down_ring.model] table
# (which sets max_depth_fraction), the cushion's into an inline table.
lines = [l for l in t.splitlines(True) if not l.startswith('max_depth_fraction = ')]
t = ''.join(lines)
if '[hold_down_ring.model]\n' not in t: raise SystemExit('no [hold_down_ring.model] table in ' + src)
t = t.replace('[hold_down_ring.model]\n', '[hold_down_ring.model]\n' + keys(0.025), 1)
cushion = 'thickness = 0.020             # m, rubber sleeve around the ring tube (assumed)'
if cushion not in t: raise SystemExit('no cushion thickness line in ' + src)
t = t.replace(cushion, 'thickness = 0.020\nmodel = { ' + keys(0.020).strip().replace('\n', ', ') + ' }', 1)
open(dst, 'w').write(t)
PY
  /usr/bin/time -f "refine $refine: %e s wall, %U s user" \
    "$build/simchair" -q rubber "$dir/installation.toml" --out "$dir/rubber"
done
python3 - "$out" <<'PY'
import sys, csv
out = sys.argv[1]
def rows(path):
    lines = [l for l in open(path) if not l.startswith('#')]
    return list(csv.DictReader(lines))
def at(depths, values, d):
    for i in range(1, len(depths)):
        if depths[i] >= d:
            w = (d - depths[i-1]) / (depths[i] - depths[i-1])
            return values[i-1] + w * (values[i] - values[i-1])
    raise SystemExit('depth %g not reached' % d)
res = {}
for k in (1, 2, 3):
    r = rows('%s/refine-%d/rubber/hold_down_insert.csv' % (out, k))
    line = {'insert': at([float(x['depth_m']) for x in r], [float(x['force_N']) for x in r], 0.3 * 0.025)}
    r = rows('%s/refine-%d/rubber/guide_ring_cushion.csv' % (out, k))
    for off in sorted({x['offset_m'] for x in r}, key=float):
        s = [x for x in r if x['offset_m'] == off]
        line['cushion offset %s m' % off] = at([float(x['depth_m']) for x in s], [float(x['F_res_N']) for x in s], 0.3 * 0.020)
    res[k] = line
print('%-26s %14s %14s %14s %12s %12s' % ('curve at 30 % depth', 'default [N]', 'h/2 [N]', 'h/3 [N]', 'default-h/3', 'h/2-h/3'))
for name in res[1]:
    a, b, c = res[1][name], res[2][name], res[3][name]
    print('%-26s %14.2f %14.2f %14.2f %11.2f%% %11.2f%%' % (name, a, b, c, 100 * (a - c) / c, 100 * (b - c) / c))
PY
