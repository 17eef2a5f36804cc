// Statements of Luger's paper that a run of the paper's load cases (Table 1:
// LC1 the empty chair, LC6 the fully loaded one) can be checked for from
// its own files (issue 14's "a reference on which the paper holds";
// tests/pipeline/reference_run_regression_test.cpp checks these and more on
// the reference). `simchair sensitivity` says which still hold at each level.
#pragma once

#include <string>
#include <vector>

#include "pipeline/run_comparison.h"

namespace simchair {

struct PaperStatement {
  std::string text;  // "1: the empty chair (LC1) touches neither ring at the nominal speed"
  bool holds = false;
  bool applicable = true;  // false: the run has not the load case and speed it needs
};

// At the nominal speed (the run's speed closest to it):
// 1. the empty chair (LC1) touches neither ring;
// 2. the fully loaded chair (LC6) has the largest |C| and |M_C| of the load cases;
// 7. every passage stays on computed curves (no table's linear extension acted).
std::vector<PaperStatement> CheckPaperStatements(const DesignFacts& run, double nominal_speed_m_per_s);

}  // namespace simchair
