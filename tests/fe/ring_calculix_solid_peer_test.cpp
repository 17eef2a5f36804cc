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

#include "fe/calculix_tube_solid_model.h"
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

}  // namespace
}  // namespace simchair
