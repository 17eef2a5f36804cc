#!/usr/bin/env bash
# The whole robustness grid of the rubber curves (issue 26; docs/rubber-model.md
# "Robustness grid"): the insert and the cushion (offset 0) about the reference
# over shear modulus x0.5 .. x2 (bulk kept, and bulk/shear kept), friction
# 0 .. 0.8, thickness x0.6 and x1.6, head or arm radius x0.5 and x2, and
# 10, 20, 40 requested increments, each to 65 % (insert) or 60 % (cushion) of
# its thickness. CI runs a subset of the same test
# (tests/fe/rubber_stepping_regression_test.cpp); this runs every point and
# prints one line per point (rows, Newton iterations, cutbacks, wall time,
# depth reached, force) or the stop with its reason.
# Usage: scripts/rubber-robustness-grid.sh [BUILD_DIR]
set -euo pipefail
build="${1:-build}"
SIMCHAIR_RUBBER_GRID=full "$build/tests/fe_rubber_stepping_regression_test" \
  --gtest_filter='RubberStepping.InsertGrid:RubberStepping.CushionGrid:RubberStepping.InsertCurves*'
