// The `simchair combine` stage: the effective spring characteristics the
// dynamics consumes, from the tables of `simchair ring` and `simchair rubber`.
//
//   guide_ring_effective.csv       depth_m, F_res_N, alpha_deg, F_h_N, F_v_N (+ rubber_depth_m,
//                                  ring_u_r_m, ring_u_z_m): the steel ring k1 at
//                                  guide_ring.position in series with the rubber cushion at
//                                  approach offset 0 (series_spring.h; paper Figs. 10, 13).
//                                  depth = displacement of the hanger arm into the unloaded
//                                  cushion surface; forces of the cushion on the arm, F_h
//                                  positive outward, F_v positive up.
//   guide_ring_effective_grid.csv  position_deg, depth_m, ... the same over the k1 table's
//                                  load positions 0 .. 180/feet deg (a tensor grid)
//   guide_ring_effective_offsets.csv  offset_m, depth_m, ... the same at guide_ring.position
//                                  for every approach offset of the cushion FE (a tensor grid):
//                                  the table simulate uses (dynamics/cushion_force_table.h)
//   hold_down_ring.csv             phi_rad, M_Nm, depth_m, force_N: the insert's force-depth
//                                  curve (what simulate uses, along the insert's normal) and as
//                                  the moment about +y0 in the nominal state at the derived
//                                  contact angle (hold_down_ring_moment.h); steel taken as rigid
//   guide_ring_effective.svg, hold_down_ring.svg  each characteristic beside its parts
//                                  (paper Figs. 13 and 9)
//
// A missing input table, or one whose input_hash is not what the current
// installation gives (RingStageInputHash / RubberStageInputHash), is an
// InputError naming the command to rerun.
#pragma once

#include <filesystem>
#include <string>

#include "core/installation.h"
#include "core/log.h"
#include "core/table_provenance.h"
#include "stages/stage_descriptor.h"
#include "stages/stage_inputs.h"

namespace simchair {

struct CombineInputs {
  std::filesystem::path ring_k1;             // guide_ring_k1.csv of `simchair ring`
  std::filesystem::path hold_down_insert;    // hold_down_insert.csv of `simchair rubber`
  std::filesystem::path guide_ring_cushion;  // guide_ring_cushion.csv of `simchair rubber`
  // The three tables in one directory (the `--out DIR` of ring and rubber).
  static CombineInputs InDirectory(const std::filesystem::path& dir);
};

// Reads the ring's and the rubber's tables, the load position and what places
// the hold-down insert; writes the effective tables.
const StageDescriptor& CombineStage();
// DeclaredInputHash of CombineStage() with the three tables' contents (a
// marker when absent).
std::string CombineStageInputHash(const Installation& installation, const CombineInputs& inputs);

// What the stage knows of the stages before it, cut from the installation
// beside its inputs value: the input hashes the ring's and rubber's tables
// must carry (a stale table is refused) and what the tables it writes say
// they were made for (core/table_provenance.h). Not in its own hash: they
// follow from the upstream stages' inputs, whose tables' contents -- their
// input_hash lines with them -- are in it.
struct CombineUpstream {
  std::string ring_hash, rubber_hash;
  TableProvenance hold_down_made_for, guide_ring_made_for;
  static CombineUpstream From(const Installation& installation);
};
std::string CombineStageInputHash(const CombineStageInputs& inputs, const CombineUpstream& upstream,
                                  const CombineInputs& tables);

// Runs on its inputs value and upstream alone (stages/stage_inputs.h); the
// installation's form cuts both and runs on them.
void RunCombineStage(const CombineStageInputs& inputs, const CombineUpstream& upstream, const CombineInputs& tables,
                     const std::filesystem::path& out_dir, const Log& log);
void RunCombineStage(const Installation& installation, const CombineInputs& inputs,
                     const std::filesystem::path& out_dir, const Log& log);

}  // namespace simchair
