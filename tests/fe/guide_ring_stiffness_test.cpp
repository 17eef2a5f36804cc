// The guide ring's k1 (paper Figs. 11-12): a thin ring against Roark,
// Maxwell-Betti symmetry, symmetry about mid-segment, mesh convergence and
// the direction of redesigns.
#include "fe/guide_ring_stiffness.h"

#include <gtest/gtest.h>

#include "tests/meshes/reference_guide_ring_steel.h"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace simchair::guide_ring_stiffness_test {
namespace {

constexpr double kPi = std::numbers::pi;

GuideRingSteelParameters ReferenceSteel() { return testing::ReferenceGuideRingSteel(); }

// Free thin ring in the x-y plane pinched by two opposed radial loads P at
// theta = 90 and 270 deg. Roark (Formulas for Stress and Strain, Table 9.2
// case 1, thin ring): decrease of the loaded diameter P R^3/(E I)(pi/4 - 2/pi),
// increase of the other P R^3/(E I)(2/pi - 1/2). The ring here is not so thin
// that hoop stretching and shear can be dropped (together ~1 %), so they are
// added as Castigliano gives them for the uncoupled strain energy
// M^2/2EI + N^2/2EA + V^2/2GAs: +pi P R/4 (1/EA + 1/GAs) and
// -P R/(2 E A) + P R/(2 G As). Rigid-body modes are removed by symmetric
// restraints that carry no load.
TEST(ThinRing, TwoOpposedRadialLoadsMatchRoark) {
  const double R = 2.2, P = 1000.0;
  const int n = 288;  // 1.25 deg per element, as in the guide ring's default
  const BeamSection s = BeamSectionFromDesignation("CHS 114.3x5", 210.0 / 162.0 - 1.0, "test");
  FrameStructure ring;
  ring.material = {210e9, 81e9};
  ring.sections = {s};
  ring.nodes_0.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    ring.nodes_0.row(i) << R * std::cos(t), R * std::sin(t), 0.0;
    ring.members.push_back({i, (i + 1) % n, 0, Eigen::Vector3d::UnitZ()});
  }
  ring.restrained.assign(static_cast<size_t>(ring.dof_count()), false);
  for (int i = 0; i < n; ++i) {
    for (int d : {2, 3, 4}) ring.restrained[static_cast<size_t>(6 * i + d)] = true;  // out of plane
  }
  const int right = 0, top = n / 4, left = n / 2, bottom = 3 * n / 4;
  ring.restrained[static_cast<size_t>(6 * top + 0)] = true;
  ring.restrained[static_cast<size_t>(6 * bottom + 0)] = true;
  ring.restrained[static_cast<size_t>(6 * right + 1)] = true;
  ring.restrained[static_cast<size_t>(6 * left + 1)] = true;
  const LinearStaticSolver solver(AssembleFrameStiffness(ring), ring.restrained);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(ring.dof_count(), 1);
  f(6 * top + 1, 0) = -P;
  f(6 * bottom + 1, 0) = P;
  const Eigen::MatrixXd u = solver.Solve(f);
  const double decrease = -(u(6 * top + 1, 0) - u(6 * bottom + 1, 0));
  const double increase = u(6 * right + 0, 0) - u(6 * left + 0, 0);

  const double E = 210e9, G = 81e9;
  const double bending = P * R * R * R / (E * s.Iy_m4);
  const double expected_decrease =
      bending * (kPi / 4 - 2 / kPi) + kPi * P * R / 4 * (1 / (E * s.area_m2) + 1 / (G * s.shear_area_y_m2));
  const double expected_increase =
      bending * (2 / kPi - 0.5) - P * R / (2 * E * s.area_m2) + P * R / (2 * G * s.shear_area_y_m2);
  EXPECT_NEAR(decrease / expected_decrease, 1.0, 1e-3);
  EXPECT_NEAR(increase / expected_increase, 1.0, 1e-3);
  // The bending-only thin-ring formula alone is ~1 % off: the added terms matter.
  EXPECT_GT(std::abs(decrease / (bending * (kPi / 4 - 2 / kPi)) - 1.0), 3e-3);
}

double Relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

// k1 comes from W^T W (forward substitution only), symmetric by construction;
// so reciprocity is checked on full displacement solves: the radial
// displacement under a unit vertical load equals the vertical one under a
// unit radial load, and both equal the fast path's compliance.
TEST(GuideRingStiffness, MaxwellBettiSymmetry) {
  const GuideRingSteelParameters steel = ReferenceSteel();
  const GuideRingStiffness k = ComputeGuideRingStiffness(steel);
  ASSERT_EQ(k.points.size(), 31u);
  const LinearStaticSolver solver(AssembleFrameStiffness(k.structure), k.structure.restrained);
  for (size_t i = 0; i < k.points.size(); i += 5) {
    const GuideRingStiffnessPoint& p = k.points[i];
    const Eigen::Index base = 6 * k.mesh.load_nodes[i];
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(k.structure.dof_count(), 3);
    f.block<3, 1>(base, 0) = RingRadialUnit(p.theta_rad);
    f(base + 2, 1) = 1.0;
    f.block<3, 1>(base, 2) = RingTangentialUnit(p.theta_rad);
    const Eigen::MatrixXd u = solver.Solve(f);
    Eigen::Matrix3d C;
    for (int c = 0; c < 3; ++c) C.col(c) = f.block<3, 3>(base, 0).transpose() * u.block<3, 1>(base, c);
    const double scale = std::sqrt(C(0, 0) * C(1, 1));
    EXPECT_LT(std::abs(C(0, 1) - C(1, 0)), 1e-10 * scale) << i;
    EXPECT_LT(std::abs(C(0, 2) - C(2, 0)), 1e-10 * C.norm()) << i;
    EXPECT_LT((C - p.compliance_rzt_m_per_N).norm(), 1e-9 * C.norm()) << i;
    // The coupling itself is not negligible, so the check is not vacuous.
    EXPECT_GT(std::abs(C(0, 1)), 1e-3 * scale) << i;
    const double k_scale = std::sqrt(p.k1_N_per_m(0, 0) * p.k1_N_per_m(1, 1));
    EXPECT_LT(std::abs(p.k1_N_per_m(0, 1) - p.k1_N_per_m(1, 0)), 1e-10 * k_scale) << i;
  }
  for (const GuideRingStiffnessPoint& p : k.points) {
    EXPECT_GT(p.k1_N_per_m(0, 0), 0.0);
    EXPECT_GT(p.k1_N_per_m.determinant(), 0.0);
  }
  // The deformed shapes: a radial unit load at a foot moves that node outwards.
  const Eigen::Index foot = 6 * k.mesh.load_nodes.front();
  EXPECT_NEAR(RingRadialUnit(0.0).dot(k.unit_radial_load_displacements.block<3, 1>(foot, 0)),
              k.points.front().compliance_rzt_m_per_N(0, 0), 1e-12 * k.points.front().compliance_rzt_m_per_N(0, 0));
}

// Loads over a whole segment, foot 0 to foot 1: mirror symmetry about
// mid-segment keeps r and z and flips t, so k_rr, k_zz, k_rz, k_tt are
// symmetric and k_rt, k_zt antisymmetric.
TEST(GuideRingStiffness, SymmetricAboutMidSegment) {
  GuideRingSteelParameters steel = ReferenceSteel();
  steel.load_points = 21;
  const GuideRingStiffness k = ComputeGuideRingStiffness(steel, {.full_segment_load_points = true});
  const int n = static_cast<int>(k.points.size());
  const double segment = 2 * kPi / steel.feet;
  for (int i = 0; i < n; ++i) {
    const GuideRingStiffnessPoint& a = k.points[static_cast<size_t>(i)];
    const GuideRingStiffnessPoint& b = k.points[static_cast<size_t>(n - 1 - i)];
    EXPECT_NEAR(a.theta_rad + b.theta_rad, segment, 1e-12);
    const double scale = a.k1_rzt_N_per_m.norm();
    Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
    mirror(2, 2) = -1.0;
    EXPECT_LT((a.k1_rzt_N_per_m - mirror * b.k1_rzt_N_per_m * mirror).norm(), 1e-9 * scale) << i;
    EXPECT_LT((a.k1_N_per_m - b.k1_N_per_m).norm(), 1e-9 * a.k1_N_per_m.norm()) << i;
  }
  // ... and it is not trivially symmetric: k_rt changes sign across mid-segment.
  EXPECT_GT(std::abs(k.points[5].k1_rzt_N_per_m(0, 2)), 1e-3 * k.points[5].k1_rzt_N_per_m(0, 0));
}

// Fig. 11: a purely horizontal (radial) load makes the load point move
// vertically between two feet, so k_rz does not vanish there; at a foot the
// vertical stiffness is at least the foot's axial stiffness.
TEST(GuideRingStiffness, CouplingAndFootStiffnessArePhysical) {
  const GuideRingSteelParameters steel = ReferenceSteel();
  const GuideRingStiffness k = ComputeGuideRingStiffness(steel);
  const auto& foot = k.points.front();
  const auto& mid = k.points.back();
  const BeamSection f = BeamSectionFromDesignation(steel.foot_section, 0.3, "test");
  EXPECT_GT(foot.k1_N_per_m(1, 1), 210e9 * f.area_m2 / 0.45);
  EXPECT_LT(mid.k1_N_per_m(0, 0), foot.k1_N_per_m(0, 0));
  EXPECT_LT(mid.k1_N_per_m(1, 1), foot.k1_N_per_m(1, 1));
  const double coupling = std::abs(mid.compliance_rzt_m_per_N(1, 0)) /
                          std::sqrt(mid.compliance_rzt_m_per_N(0, 0) * mid.compliance_rzt_m_per_N(1, 1));
  EXPECT_GT(coupling, 0.05);
}

// The default discretisation (24 ring elements per segment, refined at the 31
// load points to 60, 4 per foot) is within 0.5 % of a 4x finer mesh.
TEST(GuideRingStiffness, DefaultMeshWithinHalfPercentOfFourTimesFiner) {
  const GuideRingSteelParameters coarse = ReferenceSteel();
  GuideRingSteelParameters fine = coarse;
  const GuideRingStiffness kc = ComputeGuideRingStiffness(coarse);
  fine.elements_per_segment = 4 * kc.mesh.ring_elements_per_segment;
  fine.elements_per_foot = 4 * coarse.elements_per_foot;
  const GuideRingStiffness kf = ComputeGuideRingStiffness(fine);
  EXPECT_EQ(kf.mesh.ring_elements_per_segment, 4 * kc.mesh.ring_elements_per_segment);
  for (size_t i = 0; i < kc.points.size(); ++i) {
    const Eigen::Matrix2d& c = kc.points[i].k1_N_per_m;
    const Eigen::Matrix2d& f = kf.points[i].k1_N_per_m;
    EXPECT_LT(Relative(c(0, 0), f(0, 0)), 5e-3) << i;
    EXPECT_LT(Relative(c(1, 1), f(1, 1)), 5e-3) << i;
    EXPECT_LT(std::abs(c(0, 1) - f(0, 1)), 5e-3 * std::sqrt(f(0, 0) * f(1, 1))) << i;
  }
  // Also with only two load points, where the grid alone sets the mesh.
  GuideRingSteelParameters sparse = coarse;
  sparse.load_points = 2;
  GuideRingSteelParameters sparse_fine = sparse;
  sparse_fine.elements_per_segment *= 4;
  sparse_fine.elements_per_foot *= 4;
  const GuideRingStiffness sc = ComputeGuideRingStiffness(sparse);
  const GuideRingStiffness sf = ComputeGuideRingStiffness(sparse_fine);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_LT(Relative(sc.points[i].k1_N_per_m(0, 0), sf.points[i].k1_N_per_m(0, 0)), 5e-3) << i;
    EXPECT_LT(Relative(sc.points[i].k1_N_per_m(1, 1), sf.points[i].k1_N_per_m(1, 1)), 5e-3) << i;
  }
}

TEST(GuideRingStiffness, RedesignsMoveK1TheExpectedWay) {
  const GuideRingSteelParameters base = ReferenceSteel();
  const GuideRingStiffness k0 = ComputeGuideRingStiffness(base);
  const Eigen::Matrix2d mid0 = k0.points.back().k1_N_per_m;

  GuideRingSteelParameters more_feet = base;
  more_feet.feet = 16;  // shorter spans: stiffer at mid-segment
  const Eigen::Matrix2d mid16 = ComputeGuideRingStiffness(more_feet).points.back().k1_N_per_m;
  EXPECT_GT(mid16(0, 0), 1.2 * mid0(0, 0));
  EXPECT_GT(mid16(1, 1), 1.2 * mid0(1, 1));

  GuideRingSteelParameters heavier = base;
  heavier.ring_section = "CHS 139.7x6.3";  // larger tube: stiffer everywhere between feet
  const GuideRingStiffness kh = ComputeGuideRingStiffness(heavier);
  EXPECT_GT(kh.points.back().k1_N_per_m(0, 0), 1.2 * mid0(0, 0));
  EXPECT_GT(kh.points.back().k1_N_per_m(1, 1), 1.2 * mid0(1, 1));

  GuideRingSteelParameters larger = base;
  larger.radius_m = 2.6;  // same 12 feet, longer spans: softer at mid-segment
  const Eigen::Matrix2d midR = ComputeGuideRingStiffness(larger).points.back().k1_N_per_m;
  EXPECT_LT(midR(0, 0), 0.9 * mid0(0, 0));
  EXPECT_LT(midR(1, 1), 0.9 * mid0(1, 1));

  GuideRingSteelParameters pinned = base;
  pinned.foot_support = GuideRingSteelParameters::FootSupport::kPinned;
  const Eigen::Matrix2d foot_pinned = ComputeGuideRingStiffness(pinned).points.front().k1_N_per_m;
  EXPECT_LT(foot_pinned(0, 0), k0.points.front().k1_N_per_m(0, 0));

  GuideRingSteelParameters rhs = base;
  rhs.ring_section = "RHS 120x80x6";  // a box ring also works
  const GuideRingStiffness kr = ComputeGuideRingStiffness(rhs);
  EXPECT_GT(kr.points.back().k1_N_per_m(1, 1), 0.0);
}

TEST(GuideRingStiffness, BadMaterialAndSectionAreInputErrors) {
  GuideRingSteelParameters steel = ReferenceSteel();
  steel.shear_modulus_Pa = 60e9;  // Poisson's ratio E/(2G) - 1 = 0.75
  EXPECT_THROW(ComputeGuideRingStiffness(steel), InputError);
  steel = ReferenceSteel();
  steel.foot_section = "HEB 200";
  try {
    ComputeGuideRingStiffness(steel);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("foot_section"), std::string::npos);
  }
}

}  // namespace
}  // namespace simchair::guide_ring_stiffness_test
