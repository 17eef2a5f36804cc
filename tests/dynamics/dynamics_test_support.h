// Shared helpers of the dynamics tests: hand-built carriers, synthetic spring
// tables (physically plausible, see docs/dynamics.md) for the unit tests, the
// reference installation and the tables the pipeline produces for it.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <filesystem>
#include <string>

#include "core/installation.h"
#include "core/spring_table.h"
#include "dynamics/simulate_stage.h"

namespace simchair::testing {

inline double Deg(double degrees) { return degrees * M_PI / 180.0; }

inline SpringTable MakeTable(const std::vector<std::string>& columns, const Eigen::MatrixXd& values,
                             const std::string& out_of_range = "") {
  SpringTable table;
  table.columns = columns;
  table.values = values;
  table.metadata = NewTableMetadata("dynamics test", "0");
  if (!out_of_range.empty()) table.metadata.entries.push_back({"out_of_range", out_of_range});
  return table;
}

// Liner righting moment at the installation's rope tension (180 kN): Eq. (2)
// applied to the bundled pull test's 180 kN series gives ~440 N m at 1.4 deg,
// ~1020 N m at 7.5 deg, ~1230 N m at 12 deg, which
// M = -(800 tanh(phi / 0.045) + 2000 phi) N m follows within ~10 %.
inline SpringTable SyntheticLinerTable(double phi_max = 0.6) {
  const int n = 121;
  Eigen::MatrixXd v(n, 4);
  for (int i = 0; i < n; ++i) {
    const double phi = -phi_max + 2.0 * phi_max * i / (n - 1);
    const double m = -(800.0 * std::tanh(phi / 0.045) + 2000.0 * phi);
    v.row(i) << phi, m, 0.95 * m, 1.05 * m;
  }
  return MakeTable({"phi_rad", "M_Nm", "M_lo_Nm", "M_hi_Nm"}, v);
}

// Hold-down ring: a stiffening rubber insert at lever 0.18 m,
// M = 2.5e4 d (1 + 20 d), d = phi_c - phi, for phi from phi_c - 0.4 up to phi_c.
inline SpringTable SyntheticHoldDownTable(double contact_angle_rad, double span_rad = 0.4) {
  const int n = 41;
  Eigen::MatrixXd v(n, 2);
  for (int i = 0; i < n; ++i) {
    const double d = span_rad * (1.0 - static_cast<double>(i) / (n - 1));
    v.row(i) << contact_angle_rad - d, 2.5e4 * d * (1.0 + 20.0 * d);
  }
  return MakeTable({"phi_rad", "M_Nm"}, v);
}

// Guide ring: cushion and ring in series, F_h = 2e5 d (1 + d / 0.01), F_v = -0.2 F_h, d up to 60 mm.
inline SpringTable SyntheticGuideRingTable(double depth_max_m = 0.06) {
  const int n = 31;
  Eigen::MatrixXd v(n, 5);
  for (int i = 0; i < n; ++i) {
    const double d = depth_max_m * i / (n - 1);
    const double fh = 2e5 * d * (1.0 + d / 0.01);
    const double fv = -0.2 * fh;
    v.row(i) << d, std::hypot(fh, fv), std::atan2(fh, fv) * 180.0 / M_PI, fh, fv;
  }
  return MakeTable({"depth_m", "F_res_N", "alpha_deg", "F_h_N", "F_v_N"}, v);
}

inline std::filesystem::path ReferenceInstallationFile() {
  return std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";
}

// The tables `simchair run` produces for the reference installation
// (fit-liner/liner_moment.csv, combine/hold_down_ring.csv,
// combine/guide_ring_effective.csv), checked in under
// tests/dynamics/reference_tables/ (SOURCE.md there: command and commit).
inline std::filesystem::path ReferenceTablesDirectory() {
  return std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "tests/dynamics/reference_tables";
}

inline SimulateOptions WithReferenceTables(SimulateOptions options) {
  const std::filesystem::path dir = ReferenceTablesDirectory();
  options.liner_table = dir / "liner_moment.csv";
  options.hold_down_table = dir / "hold_down_ring.csv";
  options.guide_ring_table = dir / "guide_ring_effective.csv";
  return options;
}

// Read through the stage's own reader (required columns, layout, out_of_range policy).
inline PassageTables ReferenceTables() { return ReadPassageTables(WithReferenceTables(SimulateOptions{})); }

inline PassageTables SyntheticTables(const Installation& installation) {
  PassageTables tables;
  tables.liner = SyntheticLinerTable();
  tables.hold_down = SyntheticHoldDownTable(installation.hold_down_ring.contact_angle_rad);
  tables.guide_ring = SyntheticGuideRingTable();
  return tables;
}

// The reference carrier's body data (LC1, empty chair), built by hand.
inline CarrierModel EmptyChairModel() {
  CarrierModel m;
  m.mass.grip_mass_kg = 14.0;
  m.mass.I_G1_1 = Eigen::Vector3d(0.14, 0.16, 0.06).asDiagonal();
  m.mass.body2_mass_kg = 159.13;
  m.mass.I_G2_2 = Eigen::Vector3d(40.0, 58.0, 52.0).asDiagonal();
  m.geometry.p_AG1_1 = Eigen::Vector3d(0.06, 0.0, -0.10);
  m.geometry.p_AC_1 = Eigen::Vector3d(0.10, 0.0, -0.22);
  m.geometry.p_AS_1 = Eigen::Vector3d(0.05, 0.0, -0.06);
  m.geometry.p_CG2_2 = Eigen::Vector3d(-0.1053, 0.0, -1.95);
  m.geometry.p_CH_2 = 0.18 / m.geometry.p_AC_1.norm() * m.geometry.p_AC_1 - m.geometry.p_AC_1;
  m.geometry.p_CP_2 = Eigen::Vector3d(0.0, 0.0, -0.90 + 0.22);
  m.forces.grip_mass_kg = m.mass.grip_mass_kg;
  m.forces.body2_mass_kg = m.mass.body2_mass_kg;
  return m;
}

// A loaded, asymmetric carrier (products of inertia, forward offset) for
// checks that must exercise every coupling.
inline CarrierModel AsymmetricModel() {
  CarrierModel m = EmptyChairModel();
  m.mass.body2_mass_kg = 469.13;
  m.mass.I_G1_1 << 0.14, 0.005, 0.01, 0.005, 0.16, 0.0, 0.01, 0.0, 0.06;
  m.mass.I_G2_2 << 150.0, 3.0, -5.0, 3.0, 170.0, 8.0, -5.0, 8.0, 160.0;
  m.geometry.p_AG1_1 = Eigen::Vector3d(0.06, 0.01, -0.10);
  m.geometry.p_CG2_2 = Eigen::Vector3d(-0.10, 0.06, -1.90);
  m.forces.grip_mass_kg = m.mass.grip_mass_kg;
  m.forces.body2_mass_kg = m.mass.body2_mass_kg;
  return m;
}


// Golden peak files (tests/dynamics/golden/*.csv: name,value,t_s,phase):
// every peak of one passage against the file, to `relative` of each value
// plus `relative` of the largest peak of the same unit (N, N m; 1e-3 of
// `relative` rad for the angles); the peak times to 2 ms where the value is
// well above that floor. SIMCHAIR_UPDATE_GOLDEN=1 rewrites the file instead
// (the test is then skipped): a change of golden numbers is a reviewed commit.
inline void ExpectPeaksMatchGoldenFile(const PassageSummary& summary, const std::string& name, double relative,
                                       const std::string& header) {
  const std::filesystem::path file = std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "tests/dynamics/golden" / name;
  std::vector<PeakValue> ours = summary.peaks;
  ours.push_back(summary.phi_min);
  ours.push_back(summary.phi_max);
  if (std::getenv("SIMCHAIR_UPDATE_GOLDEN")) {
    std::ofstream out(file);
    out << "# " << header << "\n" << "name,value,t_s,phase\n";
    out.precision(17);
    for (const PeakValue& v : ours) out << v.name << ',' << v.value << ',' << v.t_s << ',' << static_cast<int>(v.phase) << '\n';
    GTEST_SKIP() << "golden file rewritten";
  }
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << file;
  std::map<std::string, std::pair<double, double>> golden;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("name,", 0) == 0) continue;
    std::stringstream s(line);
    std::string key, value, t;
    std::getline(s, key, ',');
    std::getline(s, value, ',');
    std::getline(s, t, ',');
    golden[key] = {std::stod(value), std::stod(t)};
  }
  ASSERT_EQ(golden.size(), ours.size()) << file;
  auto ends_with = [](const std::string& a, const char* b) { return a.size() >= std::strlen(b) && a.ends_with(b); };
  double scale_N = 0.0, scale_Nm = 0.0;
  for (const auto& [key, v] : golden) {
    if (ends_with(key, "_N")) scale_N = std::max(scale_N, std::abs(v.first));
    if (ends_with(key, "_Nm")) scale_Nm = std::max(scale_Nm, std::abs(v.first));
  }
  for (const PeakValue& v : ours) {
    ASSERT_TRUE(golden.count(v.name)) << v.name;
    const double g = golden[v.name].first;
    const double floor = ends_with(v.name, "_N") ? relative * scale_N
                         : ends_with(v.name, "_Nm") ? relative * scale_Nm
                                                    : 1e-3 * relative;
    EXPECT_NEAR(v.value, g, relative * std::abs(g) + floor) << v.name;
    if (std::abs(g) > 100.0 * floor) {
      EXPECT_NEAR(v.t_s, golden[v.name].second, 2e-3) << v.name;
    }
  }
}

}  // namespace simchair::testing
