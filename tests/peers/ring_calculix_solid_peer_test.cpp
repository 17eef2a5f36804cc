// Continuum peer for the shear kinematics of the guide ring's frame model
// (paper Figs. 11-12; docs/ring-model.md, "CalculiX comparison and its
// residual"): CalculiX 2.20 (`ccx`) models of circular hollow sections as
// 20-node hexahedra (C3D20R), i.e. 3-D elasticity, no beam theory.
//
//  1. Straight cantilevers of the reference ring tube over one span between
//     feet (CHS 114.3x5, 2 pi 2.2 m / 12) and of the foot (CHS 76.1x4,
//     0.45 m), 1 N transverse tip load spread over the tip section as a
//     uniform traction, against P L^3/(3 E I) + P L/(G A_s): the continuum
//     agrees with A_s from meshes/beam_section.h (Cowper's coefficient, about
//     0.53 A) and is clearly softer than A_s = A; ccx's B32R PIPE beam (one
//     C3D20R brick per element) is stiffer than the continuum.
//  2. The whole reference ring on its 12 feet as hex20 tubes against
//     simchair's shipped frame model (computed here through the library).
//
// Run alone with `ctest -L peer`; needs ccx on PATH.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "core/error.h"
#include "peers/calculix_tube_solid_model.h"
#include "fe/guide_ring_stiffness.h"
#include "meshes/beam_section.h"
#include "tests/meshes/reference_guide_ring_steel.h"

namespace simchair {
namespace {

std::filesystem::path TemporaryDirectory(const std::string& name) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / ("simchair_solid_peer_" + name + "_XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

struct TubeCase {
  const char* name;
  std::string section;
  double length_m;
};

struct CantileverResult {
  double euler_bernoulli, cowper, full_area;  // closed forms, m/N
  double continuum_coarse, continuum, continuum_clamped_face, pipe_beam;  // ccx, m/N
};

// Tip deflection per N of a cantilever: closed forms and ccx models.
CantileverResult Cantilever(const TubeCase& tube) {
  const GuideRingSteelParameters steel = testing::ReferenceGuideRingSteel();
  const double E = steel.youngs_modulus_Pa, G = steel.shear_modulus_Pa, nu = E / (2 * G) - 1;
  const BeamSection s = BeamSectionFromDesignation(tube.section, nu, tube.name);
  const double L = tube.length_m;
  CantileverResult r;
  r.euler_bernoulli = L * L * L / (3 * E * s.Iy_m4);
  r.cowper = r.euler_bernoulli + L / (G * s.shear_area_z_m2);
  r.full_area = r.euler_bernoulli + L / (G * s.area_m2);

  CalculixTubeCantilever c;
  c.tube = CircularTubeDimensionsOf(tube.section, tube.name);
  c.length_m = L;
  c.youngs_modulus_Pa = E;
  c.poisson_ratio = nu;
  c.element = CalculixSolidElement::kC3D20R;
  const auto dir = TemporaryDirectory(tube.name);
  const auto run = [&](TubeSolidMeshResolution mesh, CantileverRoot root) {
    c.mesh = mesh;
    c.root = root;
    return CalculixCantileverTipDeflection(CalculixTubeCantileverInput(c), dir.string());
  };
  r.continuum_coarse = run({12, 1, 0.05}, CantileverRoot::kSectionMeanClamp);
  r.continuum = run({16, 1, 0.025}, CantileverRoot::kSectionMeanClamp);
  r.continuum_clamped_face = run({16, 1, 0.025}, CantileverRoot::kClampedFace);
  r.pipe_beam = CalculixCantileverTipDeflection(CalculixPipeBeamCantileverInput(c, 20), dir.string());
  std::filesystem::remove_all(dir);
  std::printf("%s (%s, L = %.3f m): tip deflection per N, relative to Cowper-Timoshenko %.5e m/N\n"
              "  Euler-Bernoulli %.4f, Timoshenko A_s = A %.4f\n"
              "  hex20 16x1, 25 mm, beam clamp %.4f; 12x1, 50 mm %.4f; clamped face %.4f; B32R PIPE x20 %.4f\n",
              tube.name, tube.section.c_str(), L, r.cowper, r.euler_bernoulli / r.cowper, r.full_area / r.cowper,
              r.continuum / r.cowper, r.continuum_coarse / r.cowper, r.continuum_clamped_face / r.cowper,
              r.pipe_beam / r.cowper);
  return r;
}

// Measured (docs/ring-model.md): continuum / Cowper 1.0006 (span), 1.0032
// (foot); / (A_s = A) 1.0082, 1.0246; B32R / continuum 0.986, 0.972.
void CheckCantilever(const CantileverResult& r, double pipe_beam_margin) {
  // Mesh convergence: 12 x 1 elements, 50 mm against 16 x 1, 25 mm.
  EXPECT_NEAR(r.continuum_coarse / r.continuum, 1.0, 0.002);
  // 3-D elasticity = Timoshenko with Cowper's coefficient (the frame model's).
  EXPECT_NEAR(r.continuum / r.cowper, 1.0, 0.01);
  // ... and softer than a beam that carries shear on the full area A, by at
  // least half of the difference between the two shear areas.
  EXPECT_GT(r.continuum - r.full_area, 0.5 * (r.cowper - r.full_area));
  // A fully clamped end face also holds the section's warping and Poisson
  // contraction: stiffer than a beam's clamp, but by well under 1 %.
  EXPECT_LT(r.continuum_clamped_face, r.continuum);
  EXPECT_GT(r.continuum_clamped_face, 0.99 * r.continuum);
  // ccx's one-brick expansion of a PIPE beam: stiffer than the continuum
  // (one-sided, by at least the margin measured less a third), by < 5 %.
  EXPECT_LT(r.pipe_beam, (1.0 - pipe_beam_margin) * r.continuum);
  EXPECT_GT(r.pipe_beam, 0.95 * r.continuum);
}

TEST(RingCalculixSolidPeer, StraightTubeShearFlexibilityIsCowpers) {
  const GuideRingSteelParameters steel = testing::ReferenceGuideRingSteel();
  const double span = 2.0 * std::numbers::pi * steel.radius_m / steel.feet;
  CheckCantilever(Cantilever({"ring_span", steel.ring_section, span}), 0.009);
  CheckCantilever(Cantilever({"foot", steel.foot_section, steel.foot_length_m}), 0.018);
}

// The ring tube over one span clamped at both ends, 1 N at mid-length:
// P L^3 / (192 E I) + P L / (4 G A_s). Shear is a fifth of the deflection, so
// the shear area is put to a sharper test than by the cantilevers.
TEST(RingCalculixSolidPeer, ClampedClampedSpanShearFlexibilityIsCowpers) {
  const GuideRingSteelParameters steel = testing::ReferenceGuideRingSteel();
  const double E = steel.youngs_modulus_Pa, G = steel.shear_modulus_Pa, nu = E / (2 * G) - 1;
  const BeamSection s = BeamSectionFromDesignation(steel.ring_section, nu, "ring_section");
  const double L = 2.0 * std::numbers::pi * steel.radius_m / steel.feet;
  const double bending = L * L * L / (192 * E * s.Iy_m4);
  const double cowper = bending + L / (4 * G * s.shear_area_z_m2);
  const double full_area = bending + L / (4 * G * s.area_m2);
  CalculixTubeCantilever c;
  c.tube = CircularTubeDimensionsOf(steel.ring_section, "ring_section");
  c.length_m = L;
  c.youngs_modulus_Pa = E;
  c.poisson_ratio = nu;
  c.clamped_clamped = true;
  const auto dir = TemporaryDirectory("clamped_clamped");
  const auto run = [&](TubeSolidMeshResolution mesh, CantileverRoot root, bool rigid_load) {
    c.mesh = mesh;
    c.root = root;
    c.rigid_load_section = rigid_load;
    return CalculixCantileverTipDeflection(CalculixTubeCantileverInput(c), dir.string());
  };
  const double coarse = run({12, 1, 0.05}, CantileverRoot::kClampedFace, false);
  const double faces = run({16, 1, 0.025}, CantileverRoot::kClampedFace, false);
  const double faces_rigid_load = run({16, 1, 0.025}, CantileverRoot::kClampedFace, true);
  const double means = run({16, 1, 0.025}, CantileverRoot::kSectionMeanClamp, false);
  const double pipe_beam = CalculixCantileverTipDeflection(CalculixPipeBeamCantileverInput(c, 20), dir.string());
  std::filesystem::remove_all(dir);
  std::printf("clamped-clamped span (%s, L = %.3f m), relative to Cowper-Timoshenko %.5e m/N:\n"
              "  Euler-Bernoulli %.4f, A_s = A %.4f; hex20 clamped faces %.4f (12x1, 50 mm %.4f), rigid load "
              "section %.4f, mean clamps %.4f; B32R PIPE x20 %.4f\n",
              steel.ring_section.c_str(), L, cowper, bending / cowper, full_area / cowper, faces / cowper,
              coarse / cowper, faces_rigid_load / cowper, means / cowper, pipe_beam / cowper);
  // Measured: clamped faces 1.0005 (coarse 1.0004), A_s = A would be 0.902.
  EXPECT_NEAR(coarse / faces, 1.0, 0.002);
  EXPECT_NEAR(faces / cowper, 1.0, 0.01);
  EXPECT_GT(faces - full_area, 0.8 * (cowper - full_area));
  // Ends held in the mean only are free to distort: softer (measured 1.2 %).
  EXPECT_GT(means, faces);
  EXPECT_LT(means, 1.03 * faces);
  // ccx's one-brick expansion of a PIPE beam behaves like shear on the full
  // area A (measured 0.907 of Cowper, A_s = A 0.902): 9 % stiffer than the
  // continuum here, the shear deficit of peers/calculix_beam_model.h's peer.
  EXPECT_NEAR(pipe_beam / full_area, 1.0, 0.02);
  EXPECT_LT(pipe_beam, 0.95 * faces);
}

// The reference ring on its feet: hex20 tubes in ccx against simchair's
// shipped frame model (Cowper's shear areas) at a foot, 5 deg and
// mid-segment (15 deg).
struct RingComparison {
  std::vector<double> theta_rad;
  std::vector<Eigen::Matrix2d> frame, continuum;
};

RingComparison CompareRing(const CalculixSolidRingOptions& options, const std::string& name) {
  const GuideRingSteelParameters steel = testing::ReferenceGuideRingSteel();
  const GuideRingStiffness k = ComputeGuideRingStiffness(steel);
  RingComparison r;
  for (int i : {0, 10, 30}) {
    r.theta_rad.push_back(k.mesh.load_theta_rad[static_cast<size_t>(i)]);
    r.frame.push_back(k.points[static_cast<size_t>(i)].k1_N_per_m);
  }
  const CalculixSolidDeck deck = CalculixSolidGuideRingInput(steel, r.theta_rad, options);
  const auto dir = TemporaryDirectory(name);
  r.continuum = CalculixSolidGuideRingK1(steel, r.theta_rad, options, dir.string());
  std::filesystem::remove_all(dir);
  std::printf("%s: %d nodes (%d DOF), %d hex20\n", name.c_str(), deck.node_count, 3 * deck.node_count,
              deck.element_count);
  for (size_t p = 0; p < r.theta_rad.size(); ++p) {
    const Eigen::Matrix2d& a = r.frame[p];
    const Eigen::Matrix2d& b = r.continuum[p];
    std::printf("  theta %4.1f deg: k_rr %.5g / %.5g (%+.2f %%), k_zz %.5g / %.5g (%+.2f %%), "
                "k_rz %.4g / %.4g (%+.2f %% of sqrt(k_rr k_zz))\n",
                r.theta_rad[p] * 180 / std::numbers::pi, a(0, 0), b(0, 0), 100 * (a(0, 0) / b(0, 0) - 1), a(1, 1),
                b(1, 1), 100 * (a(1, 1) / b(1, 1) - 1), a(0, 1), b(0, 1),
                100 * (a(0, 1) - b(0, 1)) / std::sqrt(b(0, 0) * b(1, 1)));
  }
  return r;
}

TEST(RingCalculixSolidPeer, WholeRingWithinThreePercentOfTheFrameModel) {
  CalculixSolidRingOptions options;  // ring 12 x 1 around/through, <= 50 mm; feet 12 x 1, <= 30 mm
  const RingComparison uniform = CompareRing(options, "ring_uniform_traction");
  ASSERT_EQ(uniform.continuum.size(), 3u);
  for (size_t p = 0; p < 3; ++p) {
    const Eigen::Matrix2d& ours = uniform.frame[p];
    const Eigen::Matrix2d& theirs = uniform.continuum[p];
    EXPECT_NEAR(ours(0, 0) / theirs(0, 0), 1.0, 0.03) << p;
    EXPECT_NEAR(ours(1, 1) / theirs(1, 1), 1.0, 0.03) << p;
    EXPECT_LT(std::abs(ours(0, 1) - theirs(0, 1)), 0.03 * std::sqrt(theirs(0, 0) * theirs(1, 1))) << p;
    EXPECT_NEAR(theirs(0, 1), theirs(1, 0), 1e-3 * std::sqrt(theirs(0, 0) * theirs(1, 1))) << p;  // Maxwell-Betti
  }
  // The residual between the feet is local deformation of the loaded section,
  // which beam theory does not have: with that section rigid the continuum
  // comes closer to the frame model (measured k_zz +2.3 % -> +1.0 %).
  options.rigid_load_sections = true;
  const RingComparison rigid = CompareRing(options, "ring_rigid_load_section");
  ASSERT_EQ(rigid.continuum.size(), 3u);
  for (size_t p = 1; p < 3; ++p) {
    EXPECT_GT(uniform.frame[p](1, 1), uniform.continuum[p](1, 1)) << p;  // the continuum is softer ...
    EXPECT_GT(rigid.continuum[p](1, 1), uniform.continuum[p](1, 1)) << p;  // ... less so with a rigid section
    EXPECT_LT(std::abs(rigid.frame[p](1, 1) / rigid.continuum[p](1, 1) - 1),
              0.6 * std::abs(uniform.frame[p](1, 1) / uniform.continuum[p](1, 1) - 1)) << p;
  }
}

TEST(RingCalculixSolidPeer, RejectsWhatTheContinuumModelCannotMesh) {
  GuideRingSteelParameters steel = testing::ReferenceGuideRingSteel();
  const std::vector<double> theta = {0.0};
  steel.ring_section = "RHS 120x80x6";
  EXPECT_THROW(CalculixSolidGuideRingInput(steel, theta), InputError);
  steel = testing::ReferenceGuideRingSteel();
  steel.foot_support = GuideRingSteelParameters::FootSupport::kPinned;
  EXPECT_THROW(CalculixSolidGuideRingInput(steel, theta), InputError);
  steel = testing::ReferenceGuideRingSteel();
  EXPECT_THROW(CalculixSolidGuideRingInput(steel, {1.0}), InputError);  // 57 deg: outside segment 0
  CalculixSolidRingOptions coarse;
  coarse.ring_mesh.elements_around = 3;
  EXPECT_THROW(CalculixSolidGuideRingInput(steel, theta, coarse), InputError);
}

}  // namespace
}  // namespace simchair
