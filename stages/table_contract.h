// The tables stages hand each other: for each, its file name, the stage that
// writes it (the folder under `simchair run --out`, the command that
// rewrites it), its columns in order with the unit in each name, and its
// layout (core/spring_table.h). The writer takes its columns from here and
// the reader its required columns, so that the two cannot drift apart; the
// file names in the pipeline and the commands come from here too.
// docs/architecture.md "Stages and the tables between them" lists them.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/spring_table.h"

namespace simchair {

struct StageDescriptor;

struct TableContract {
  std::string file;                  // "liner_moment.csv"
  // The stage that writes it (FitLinerStage): its name is the table's folder
  // in a run and its command, `simchair fit-liner` -- said once, there.
  const StageDescriptor& (*writer)();
  std::vector<std::string> columns;  // as written, in order; unit in the name
  std::vector<std::string> required; // what its readers use of it
  TableLayout layout = TableLayout::kCurve;
  bool more_columns = false;         // the writer adds columns named by the installation (per stress point)
  Eigen::Index minimum_rows = 2;     // 0: a passage without a cycle writes none

  const std::string& stage() const;  // the writer's name: "fit-liner"
  std::string Described() const;     // "liner_moment.csv (phi_rad, M_Nm, M_lo_Nm, M_hi_Nm)", for help texts
  // out_dir / stage() / file: where `simchair run --out out_dir` keeps it.
  std::filesystem::path InRun(const std::filesystem::path& out_dir) const;
  // TableReadOptions with the required columns and the layout.
  TableReadOptions ReadOptions() const;
  // A logic_error unless `table` has exactly these columns (a programming
  // error in the writer, not bad input).
  void CheckWritten(const SpringTable& table) const;
  // A table of this contract filled by column name (issue 28): each of its
  // columns given once, in any order, placed where the contract has it, so
  // that a writer cannot put a column's values under another's name.
  // logic_error for a name the contract does not have, one given twice or
  // left out, or columns of unequal length. Metadata is the caller's.
  // `more` (only where more_columns) follows them, in its order.
  using NamedColumns = std::vector<std::pair<std::string, Eigen::VectorXd>>;
  SpringTable TableOf(const NamedColumns& named_columns, const NamedColumns& more = {}) const;
};

// `simchair ring`
const TableContract& GuideRingK1Contract();             // guide_ring_k1.csv
// `simchair rubber`
const TableContract& HoldDownInsertContract();          // hold_down_insert.csv
const TableContract& GuideRingCushionContract();        // guide_ring_cushion.csv
// `simchair fit-liner`
const TableContract& LinerMomentContract();             // liner_moment.csv
// `simchair combine`
const TableContract& GuideRingEffectiveContract();      // guide_ring_effective.csv
const TableContract& GuideRingEffectiveGridContract();  // guide_ring_effective_grid.csv
const TableContract& GuideRingEffectiveOffsetsContract();  // guide_ring_effective_offsets.csv (simulate's)
const TableContract& HoldDownRingContract();            // hold_down_ring.csv
// `simchair simulate` (per passage) and the fatigue stage of `simchair run`
const TableContract& SectionCyclesContract();           // section_cycles.csv
const TableContract& PassageDamageContract();           // fatigue/passage_damage.csv
const TableContract& SpectrumDamageContract();          // fatigue/damage.csv

}  // namespace simchair
