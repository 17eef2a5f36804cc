#include "dynamics/section_stress_history.h"

#include <sstream>

namespace simchair {
namespace {

constexpr double kMPa = 1e6;

SectionLoads LoadsOf(const SectionForces& f) {
  return {f.N_N, f.Q_x_N, f.Q_y_N, f.T_Nm, f.Mb_x_Nm, f.Mb_y_Nm};
}

}  // namespace

std::optional<std::vector<CriticalPoint>> SectionAaCriticalPoints(const GripSectionParameters& section) {
  if (!section.described) return std::nullopt;
  return CriticalPoints(SectionPropertiesOf(section), section.K_t_normal, section.K_t_shear);
}

SectionStressHistory SectionStressesOver(const GripSectionParameters& spec, const PassageResult& result) {
  SectionStressHistory history;
  history.section = SectionPropertiesOf(spec);
  history.points = CriticalPoints(history.section, spec.K_t_normal, spec.K_t_shear);
  const Eigen::Index n = static_cast<Eigen::Index>(result.samples.size());
  const Eigen::Index m = static_cast<Eigen::Index>(history.points.size());
  history.sigma_MPa.resize(n, m);
  history.tau_MPa.resize(n, m);
  history.von_mises_MPa.resize(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const SectionLoads loads = LoadsOf(result.samples[static_cast<std::size_t>(i)].section);
    for (Eigen::Index p = 0; p < m; ++p) {
      const PointStress s = StressAt(history.points[static_cast<std::size_t>(p)], loads);
      history.sigma_MPa(i, p) = s.sigma_Pa / kMPa;
      history.tau_MPa(i, p) = s.tau_Pa / kMPa;
      history.von_mises_MPa(i, p) = s.von_mises_Pa / kMPa;
    }
  }
  for (Eigen::Index p = 0; p < m; ++p) {
    const Eigen::VectorXd sigma = history.sigma_MPa.col(p);
    history.sigma_cycles.push_back(
        RainflowCount(std::span<const double>(sigma.data(), static_cast<std::size_t>(sigma.size())),
                      "sigma_AA_" + history.points[static_cast<std::size_t>(p)].name + "_MPa"));
  }
  return history;
}

void AppendSectionStressColumns(const SectionStressHistory& history, SpringTable* timeseries) {
  const Eigen::Index rows = timeseries->values.rows(), first = timeseries->values.cols();
  const Eigen::Index m = static_cast<Eigen::Index>(history.points.size());
  timeseries->values.conservativeResize(rows, first + 2 * m + 1);
  for (Eigen::Index p = 0; p < m; ++p) {
    const std::string& name = history.points[static_cast<std::size_t>(p)].name;
    timeseries->columns.push_back("sigma_AA_" + name + "_MPa");
    timeseries->columns.push_back("tau_AA_" + name + "_MPa");
    timeseries->values.col(first + 2 * p) = history.sigma_MPa.col(p);
    timeseries->values.col(first + 2 * p + 1) = history.tau_MPa.col(p);
  }
  timeseries->columns.push_back("vm_AA_max_MPa");
  timeseries->values.col(first + 2 * m) = history.von_mises_MPa.rowwise().maxCoeff();
}

SectionCycles SectionCyclesOf(const SectionStressHistory& history) {
  SectionCycles cycles;
  std::string names;
  for (std::size_t p = 0; p < history.points.size(); ++p) {
    // Appended piece by piece: `"x" + std::string` trips GCC 12's false -Wrestrict (bug 105329).
    if (p > 0) names += ' ';
    names += std::to_string(p);
    names += '=';
    names += history.points[p].name;
  }
  cycles.metadata.push_back({"points", names});
  cycles.metadata.push_back({"section", history.section.description});
  cycles.metadata.push_back({"counting", "ASTM E1049-85 5.4.4 rainflow of sigma_AA_<point>_MPa, residue as "
                                         "half cycles; equal cycles merged"});
  std::vector<std::vector<RainflowCycle>> merged;
  Eigen::Index rows = 0;
  for (const std::vector<RainflowCycle>& point_cycles : history.sigma_cycles) {
    merged.push_back(MergeEqualCycles(point_cycles));
    rows += static_cast<Eigen::Index>(merged.back().size());
  }
  for (Eigen::VectorXd* column : {&cycles.point_index, &cycles.range_MPa, &cycles.mean_MPa, &cycles.count_cycles})
    column->resize(rows);
  Eigen::Index r = 0;
  for (std::size_t p = 0; p < merged.size(); ++p) {
    for (const RainflowCycle& c : merged[p]) {
      cycles.point_index(r) = static_cast<double>(p);
      cycles.range_MPa(r) = c.range, cycles.mean_MPa(r) = c.mean, cycles.count_cycles(r) = c.count;
      ++r;
    }
  }
  return cycles;
}

}  // namespace simchair
