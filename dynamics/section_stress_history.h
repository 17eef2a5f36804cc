// The stresses at the grip's cross-section A-A over one passage (issue 18):
// the section forces of every output sample (dynamics/section_forces.h) at
// the critical points of the section ([grip.section_aa], characteristics/
// section_stresses.h), their columns in timeseries.csv, and the rainflow
// cycles (ASTM E1049-85) of each point's normal stress, section_cycles.csv,
// which the pipeline's fatigue stage turns into damage.
//
// Data flows one way: characteristics/ computes stresses and cycles from plain
// numbers; this file is where the dynamics' samples meet them.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "characteristics/rainflow_count.h"
#include "characteristics/section_stresses.h"
#include "core/installation_parameters.h"
#include "core/spring_table.h"
#include "dynamics/passage_integrator.h"

namespace simchair {

struct SectionStressHistory {
  SectionProperties section;
  std::vector<CriticalPoint> points;
  Eigen::MatrixXd sigma_MPa, tau_MPa, von_mises_MPa;  // samples x points
  std::vector<std::vector<RainflowCycle>> sigma_cycles;  // per point, ranges in MPa
};

// The critical points of the installation's section; nullopt when
// grip.section_aa gives the position only. InputError naming the file and key
// for an unknown designation. Cheap: the stage checks it before simulating.
std::optional<std::vector<CriticalPoint>> SectionAaCriticalPoints(const GripSectionParameters& section);

SectionStressHistory SectionStressesOver(const GripSectionParameters& section, const PassageResult& result);

// Columns sigma_AA_<point>_MPa, tau_AA_<point>_MPa in point order, then
// vm_AA_max_MPa (the largest von Mises stress of the points), appended to the
// timeseries table (same rows). One von Mises column, not one per point: the
// time series' text is most of a passage's cost (docs/performance.md).
void AppendSectionStressColumns(const SectionStressHistory& history, SpringTable* timeseries);

// What section_cycles.csv holds (the simulate stage writes it through its
// contract, stages/table_contract.h): every point's rainflow cycles, equal
// cycles of a point merged, ranges descending; a row per merged cycle.
inline constexpr const char* kSectionCyclesFile = "section_cycles.csv";
struct SectionCycles {
  Eigen::VectorXd point_index;   // into `points`
  Eigen::VectorXd range_MPa, mean_MPa, count_cycles;
  std::vector<std::pair<std::string, std::string>> metadata;  // points (index=name), section, counting
};
SectionCycles SectionCyclesOf(const SectionStressHistory& history);


}  // namespace simchair
