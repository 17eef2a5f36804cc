#include "pipeline/paper_statements.h"

#include <cmath>

namespace simchair {

std::vector<PaperStatement> CheckPaperStatements(const DesignFacts& run, double nominal_speed_m_per_s) {
  double speed = -1.0;  // the run's speed closest to the nominal
  for (const PassageFacts& p : run.passages)
    if (speed < 0 || std::abs(p.row.speed_m_per_s - nominal_speed_m_per_s) < std::abs(speed - nominal_speed_m_per_s))
      speed = p.row.speed_m_per_s;
  const PassageFacts *lc1 = nullptr, *lc6 = nullptr;
  for (const PassageFacts& p : run.passages) {
    if (p.row.speed_m_per_s != speed) continue;
    if (p.row.load_case_id == 1) lc1 = &p;
    if (p.row.load_case_id == 6) lc6 = &p;
  }
  std::vector<PaperStatement> statements(3);
  statements[0].text = "1: the empty chair (LC1) touches neither ring at the nominal speed";
  statements[0].applicable = lc1 != nullptr;
  statements[0].holds = lc1 != nullptr && lc1->hold_down.time_s == 0.0 && lc1->guide_ring.time_s == 0.0;
  statements[1].text = "2: the fully loaded chair (LC6) loads the grip most (|C|, |M_C|) at the nominal speed";
  statements[1].applicable = lc6 != nullptr;
  statements[1].holds = lc6 != nullptr;
  for (const PassageFacts& p : run.passages)
    if (lc6 != nullptr && p.row.speed_m_per_s == speed && &p != lc6)
      for (const Governing q : {Governing::kC, Governing::kMC})
        statements[1].holds = statements[1].holds && Value(p, q) < Value(*lc6, q);
  statements[2].text = "7: every curve covers the motion of every passage";
  statements[2].holds = true;
  for (const PassageFacts& p : run.passages) statements[2].holds = statements[2].holds && !p.row.AnyTableBeyond();
  return statements;
}

}  // namespace simchair
