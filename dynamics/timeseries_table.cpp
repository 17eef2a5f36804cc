#include "dynamics/timeseries_table.h"

#include <algorithm>
#include <cmath>

#include "dynamics/contact_elements.h"

namespace simchair {

const std::vector<TimeseriesColumn>& TimeseriesColumns() {
  static const std::vector<TimeseriesColumn> columns = [] {
    std::vector<TimeseriesColumn> c = {
        {"t_s", [](const PassageSample& s) { return s.t_s; }, false},
        {"s_m", [](const PassageSample& s) { return s.s_m; }, false},
        {"phase", [](const PassageSample& s) { return static_cast<double>(s.phase); }, false},
        {"phi_rad", [](const PassageSample& s) { return s.q(0); }, false},
        {"beta_rad", [](const PassageSample& s) { return s.q(1); }, false},
        {"chi_rad", [](const PassageSample& s) { return s.q(2); }, false},
        {"phi_dot_rad_s", [](const PassageSample& s) { return s.q_dot(0); }, false},
        {"beta_dot_rad_s", [](const PassageSample& s) { return s.q_dot(1); }, false},
        {"chi_dot_rad_s", [](const PassageSample& s) { return s.q_dot(2); }, false},
        {"C_x_N", [](const PassageSample& s) { return s.joint.C_1.x(); }, true},
        {"C_y_N", [](const PassageSample& s) { return s.joint.C_1.y(); }, true},
        {"C_z_N", [](const PassageSample& s) { return s.joint.C_1.z(); }, true},
        {"MC_x_Nm", [](const PassageSample& s) { return s.joint.MC_1.x(); }, true},
        {"MC_y_Nm", [](const PassageSample& s) { return s.joint.MC_1.y(); }, true},
        {"MC_z_Nm", [](const PassageSample& s) { return s.joint.MC_1.z(); }, true},
        {"phi_ddot_rad_s2", [](const PassageSample& s) { return s.q_ddot(0); }, false},
        {"beta_ddot_rad_s2", [](const PassageSample& s) { return s.q_ddot(1); }, false},
        {"chi_ddot_rad_s2", [](const PassageSample& s) { return s.q_ddot(2); }, false},
        {"C2_x_N", [](const PassageSample& s) { return s.joint.C_2.x(); }, true},
        {"C2_y_N", [](const PassageSample& s) { return s.joint.C_2.y(); }, true},
        {"C2_z_N", [](const PassageSample& s) { return s.joint.C_2.z(); }, true},
        {"MC2_x_Nm", [](const PassageSample& s) { return s.joint.MC_2.x(); }, true},
        {"MC2_y_Nm", [](const PassageSample& s) { return s.joint.MC_2.y(); }, true},
        {"MC2_z_Nm", [](const PassageSample& s) { return s.joint.MC_2.z(); }, true},
        {"A_x_N", [](const PassageSample& s) { return s.joint.A_1.x(); }, true},
        {"A_y_N", [](const PassageSample& s) { return s.joint.A_1.y(); }, true},
        {"A_z_N", [](const PassageSample& s) { return s.joint.A_1.z(); }, true},
        {"MA_x_Nm", [](const PassageSample& s) { return s.joint.MA_1.x(); }, true},
        {"MA_y_Nm", [](const PassageSample& s) { return s.joint.MA_1.y(); }, true},
        {"MA_z_Nm", [](const PassageSample& s) { return s.joint.MA_1.z(); }, true},
        {"N_AA_N", [](const PassageSample& s) { return s.section.N_N; }, true},
        {"Q_AA_x_N", [](const PassageSample& s) { return s.section.Q_x_N; }, true},
        {"Q_AA_y_N", [](const PassageSample& s) { return s.section.Q_y_N; }, true},
        {"T_AA_Nm", [](const PassageSample& s) { return s.section.T_Nm; }, true},
        {"Mb_AA_x_Nm", [](const PassageSample& s) { return s.section.Mb_x_Nm; }, true},
        {"Mb_AA_y_Nm", [](const PassageSample& s) { return s.section.Mb_y_Nm; }, true},
        {"liner_M_Nm", [](const PassageSample& s) { return s.loads.liner_moment_Nm; }, true},
        {"torsion_M_Nm", [](const PassageSample& s) { return s.loads.torsion_moment_Nm; }, true},
    };
    // What each contact element writes, in the elements' order (the columns
    // are the same for every carrier: an element without its table writes zeros).
    const CarrierForceModel no_tables;
    const ContactElements elements(no_tables);
    for (int i = 0; i < elements.size(); ++i) elements[i].AppendColumns(i, &c);
    c.push_back({"energy_J", [](const PassageSample& s) { return s.energy_J; }, false});
    return c;
  }();
  return columns;
}

SpringTable TimeseriesTable(const PassageResult& result, const TableMetadata& metadata, std::size_t stride) {
  const std::vector<TimeseriesColumn>& columns = TimeseriesColumns();
  SpringTable table;
  for (const TimeseriesColumn& c : columns) table.columns.push_back(c.name);
  table.values.resize(static_cast<Eigen::Index>(result.samples.size()), static_cast<Eigen::Index>(columns.size()));
  for (size_t i = 0; i < result.samples.size(); ++i)
    for (size_t j = 0; j < columns.size(); ++j)
      table.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = columns[j].get(result.samples[i]);
  table.metadata = metadata;
  return EveryNthRowAndEachColumnsPeak(table, stride);
}

SpringTable EveryNthRowAndEachColumnsPeak(const SpringTable& table, std::size_t stride) {
  stride = std::max<std::size_t>(stride, 1);
  if (stride == 1) return table;
  const Eigen::Index n = table.values.rows();
  // Every stride-th row, the last, and each column's largest magnitude (so
  // that the written series still holds every peak of the samples).
  std::vector<char> keep(static_cast<std::size_t>(n), 0);
  for (Eigen::Index i = 0; i < n; i += static_cast<Eigen::Index>(stride)) keep[static_cast<std::size_t>(i)] = 1;
  if (n > 0) {
    keep[static_cast<std::size_t>(n - 1)] = 1;
    for (Eigen::Index c = 0; c < table.values.cols(); ++c) {
      Eigen::Index best = 0;
      table.values.col(c).cwiseAbs().maxCoeff(&best);
      keep[static_cast<std::size_t>(best)] = 1;
    }
  }
  SpringTable kept;
  kept.columns = table.columns;
  kept.metadata = table.metadata;
  kept.values.resize(static_cast<Eigen::Index>(std::count(keep.begin(), keep.end(), 1)), table.values.cols());
  Eigen::Index row = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (keep[static_cast<std::size_t>(i)]) kept.values.row(row++) = table.values.row(i);
  return kept;
}

void ZeroRoundOffComponents(SpringTable* table) {
  for (std::size_t x = 0; x < table->columns.size(); ++x) {
    const std::string& name = table->columns[x];
    const std::size_t at = name.find("_x_");
    if (at == std::string::npos) continue;
    const auto sibling = [&](char axis) {
      std::string n = name;
      n[at + 1] = axis;
      const auto it = std::find(table->columns.begin(), table->columns.end(), n);
      return it == table->columns.end() ? Eigen::Index{-1} : static_cast<Eigen::Index>(it - table->columns.begin());
    };
    const Eigen::Index c[3] = {static_cast<Eigen::Index>(x), sibling('y'), sibling('z')};
    if (c[1] < 0 || c[2] < 0) continue;
    for (Eigen::Index r = 0; r < table->values.rows(); ++r) {
      const Eigen::Vector3d v(table->values(r, c[0]), table->values(r, c[1]), table->values(r, c[2]));
      for (int k = 0; k < 3; ++k)
        if (std::abs(v(k)) < 1e-9 * v.norm()) table->values(r, c[k]) = 0.0;
    }
  }
}


}  // namespace simchair
