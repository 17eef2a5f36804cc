// Shared helpers of the dynamics tests: hand-built carriers, synthetic spring
// tables (physically plausible, see docs/dynamics.md) for the unit tests, the
// reference installation and the tables the pipeline produces for it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>

#include "core/installation.h"
#include "core/ring_placement.h"
#include "core/spring_table.h"
#include "stages/simulate_stage.h"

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
// combine/guide_ring_effective_offsets.csv), checked in under
// tests/dynamics/reference_tables/ (SOURCE.md there: command and commit).
inline std::filesystem::path ReferenceTablesDirectory() {
  return std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "tests/dynamics/reference_tables";
}

inline SimulateOptions WithReferenceTables(SimulateOptions options) {
  const std::filesystem::path dir = ReferenceTablesDirectory();
  options.liner_table = dir / "liner_moment.csv";
  options.hold_down_table = dir / "hold_down_ring.csv";
  options.guide_ring_table = dir / "guide_ring_effective_offsets.csv";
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

// The reference's cushion reach: tube 57.15 mm + cushion 20 mm + arm 44.5 mm.
inline constexpr double kReferenceCushionReach_m = 0.12165;

// Rings on a hand-built carrier, fixed to a wheel of rope radius R, placed (as
// the reference) so that in the nominal state (A at R + lift, beta = chi = 0)
// the head touches the insert at phi_hold_down and the arm the cushion at
// phi_guide_ring; the synthetic tables as the insert's force-depth curve
// (lever 0.18 m) and the cushion's force (the same at every offset).
inline void PlaceRingsWithSyntheticTables(CarrierModel* model, double phi_hold_down, double phi_guide_ring,
                                          double rope_radius_m = 2.4, double lift_m = 0.006,
                                          double straight_before_m = 0.0) {
  CarrierForceModel& f = model->forces;
  const Eigen::Vector3d p_AH_1 = model->geometry.p_AC_1 + model->geometry.p_CH_2;
  const Eigen::Vector3d p_AP_1 = model->geometry.p_AC_1 + model->geometry.p_CP_2;
  const InsertPlacement insert = InsertPlacementAt(p_AH_1, rope_radius_m + lift_m, phi_hold_down);
  f.hold_down_insert.point_rz = insert.point_rz;
  f.hold_down_insert.normal_rad = insert.normal_rad;
  f.hold_down_insert.clearance_m = 0.025;
  f.hold_down_insert.rope_radius_m = rope_radius_m;
  f.hold_down_insert.entry_s_m = straight_before_m;
  f.hold_down = HoldDownInsertCurve(SyntheticHoldDownTable(phi_hold_down), "hold_down_ring.csv", p_AH_1.norm());
  f.guide_ring_cushion.tube_rz = TubeCentreAt(p_AP_1, rope_radius_m + lift_m, kReferenceCushionReach_m, phi_guide_ring);
  f.guide_ring_cushion.reach_m = kReferenceCushionReach_m;
  f.guide_ring.emplace(SyntheticGuideRingTable(), "guide_ring_effective.csv");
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


}  // namespace simchair::testing
