// Cook's membrane at finite strain with a nearly incompressible neo-Hookean
// material, plane strain: the locking benchmark of the rubber element
// (fe/large_strain_element.h, mean-dilatation P2/P0 triangle) solved with the
// rubber model (fe/planar_rubber_contact_model.h, no indenter) on CGAL meshes of the
// panel drawn as a user profile (meshes/rubber_profiles.h).
//
// Benchmark (Cook 1974 geometry; finite-strain version of de Souza Neto,
// Peric, Dutko and Owen, "Design of simple low order finite elements for large
// strain analysis of nearly incompressible solids", IJSS 33 (1996) 3277-3296,
// and Elguedj, Bazilevs, Calo and Hughes, "B-bar and F-bar projection methods
// for nearly incompressible linear and non-linear elasticity and plasticity
// using higher-order NURBS elements", CMAME 197 (2008) 2732-2762):
//   tapered panel (0,0), (48,44), (48,60), (0,44) mm, clamped at x = 0;
//   uniform vertical shear on the right edge x = 48 totalling F = 100 N per mm
//   of thickness (traction 100/16 = 6.25 N/mm^2); plane strain;
//   W = mu/2 (I1b - 3) + K/2 (J - 1)^2, mu = 80.1938 N/mm^2, K = 400942 N/mm^2
//   (E = 240.565 N/mm^2, nu = 0.4999) - the same energy as
//   fe/hyperelastic_material.h with C10 = mu/2;
//   reference: vertical displacement of the tip (48, 60) converges to
//   about 6.9 mm (the F-bar curves of both papers; the OpenGeoSys benchmark
//   ufz/ogs Tests/Data/LargeDeformation/CooksMembrane reproduces them: F-bar
//   Q1, 30 x 30 elements, 6.891 mm, with the plain Q1 element at 4.70 mm).
// Units: the benchmark's mm, N and N/mm^2 (= MPa) are a consistent system, so
// the model runs in them unchanged (its SI-named fields then carry mm and
// MPa; its Newton tolerances are relative).
//
// Locking: the rubber model has no switch for the element formulation, so the
// plain displacement element (T6ReferenceData::mean_dilatation = false: the
// volumetric term at every Gauss point) is compared on the linearised problem
// assembled here from the element functions; the same harness with the
// mean-dilatation element reproduces the model's small-load answer, so the
// comparison is like for like. Measured: P2 is stiffer on coarse meshes but
// does not lock (see the last test).
#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/log.h"
#include "fe/planar_rubber_contact_model.h"
#include "meshes/rubber_profiles.h"
#include "meshes/rubber_section_mesh.h"

namespace simchair {
namespace {

constexpr double kMu = 80.1938;           // N/mm^2
constexpr double kBulk = 400942.0;        // N/mm^2
constexpr double kTotalLoad = 100.0;      // N per mm thickness, vertical
constexpr double kEdgeLength = 16.0;      // mm, right edge (48,44)-(48,60)
constexpr double kReferenceTip = 6.9;     // mm, published converged value (see above)
const Eigen::Vector2d kTip(48.0, 60.0);

HyperelasticMaterial Material() { return HyperelasticMaterial{0.5 * kMu, 0.0, kBulk}; }

bool OnClampedEdge(const Eigen::Vector2d& x, const void*) { return std::abs(x.x()) < 1e-9; }

struct CookModel {
  RubberContactProblem problem;
  int tip_node = -1;
};

// The panel meshed with element size h (uniform), clamped at x = 0, the edge
// load lumped consistently for quadratic edges: an edge of length L with
// traction t gets t L (1/6, 4/6, 1/6) at (end, mid, end).
CookModel MakeCookModel(double h) {
  const std::vector<Eigen::Vector2d> panel = {{0.0, 0.0}, {48.0, 44.0}, {48.0, 60.0}, {0.0, 44.0}};
  const RubberProfile profile = UserProfile(panel, "cook", &OnClampedEdge, nullptr);
  MeshSizing sizing;
  sizing.element_size_m = h;
  sizing.contact_element_size_m = h;
  sizing.contact_centre_m = kTip;
  sizing.contact_radius_m = 0.0;
  CookModel m;
  RubberContactProblem& p = m.problem;
  p.mesh = MeshRubberSection(profile, sizing);
  p.material = Material();
  p.kinematics = PlanarKinematics::kPlaneStrain;
  const int n = static_cast<int>(p.mesh.nodes_m.size());
  double best = 1e300;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& X = p.mesh.nodes_m[k];
    if (std::abs(X.x()) < 1e-9) p.prescribed.emplace_back(2 * k, 0.0), p.prescribed.emplace_back(2 * k + 1, 0.0);
    if ((X - kTip).norm() < best) best = (X - kTip).norm(), m.tip_node = k;
  }
  EXPECT_LT(best, 1e-9) << "the tip (48, 60) is a profile vertex, so a mesh node";
  p.external_force = Eigen::VectorXd::Zero(2 * n);
  const double traction = kTotalLoad / kEdgeLength;
  double applied = 0.0;
  for (const BoundaryEdge6& e : p.mesh.boundary) {
    const Eigen::Vector2d& a = p.mesh.nodes_m[e.nodes[0]];
    const Eigen::Vector2d& b = p.mesh.nodes_m[e.nodes[2]];
    if (std::abs(a.x() - 48.0) > 1e-9 || std::abs(b.x() - 48.0) > 1e-9) continue;
    const double L = (b - a).norm();
    const double w[3] = {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};
    for (int j = 0; j < 3; ++j) p.external_force(2 * e.nodes[j] + 1) += traction * L * w[j];
    applied += traction * L;
  }
  EXPECT_NEAR(applied, kTotalLoad, 1e-9 * kTotalLoad) << "the whole right edge is loaded";
  p.newton.relative_tolerance = 1e-10;
  return m;
}

constexpr int kIncrements = 5;

double TipDisplacementOfModel(const CookModel& m) {
  PlanarRubberContactModel model(m.problem);
  for (int i = 1; i <= kIncrements; ++i) model.AdvanceTo(static_cast<double>(i) / kIncrements, Log(Log::Level::kQuiet));
  return model.displacement()(2 * m.tip_node + 1);
}

// The linearised problem assembled from the element functions
// (T6ForceAndTangent) on the model's mesh, supports and loads, for either
// element formulation: the small-load response u = K(0)^-1 f.
class ElementHarness {
 public:
  ElementHarness(const CookModel& m, bool mean_dilatation) : p_(m.problem), tip_node_(m.tip_node) {
    ndof_ = 2 * static_cast<int>(p_.mesh.nodes_m.size());
    elements_.resize(p_.mesh.triangles.size());
    for (size_t e = 0; e < elements_.size(); ++e) {
      T6Coordinates X;
      for (int a = 0; a < kT6Nodes; ++a) X.row(a) = p_.mesh.nodes_m[p_.mesh.triangles[e][a]].transpose();
      EXPECT_TRUE(MakeT6ReferenceData(X, p_.kinematics, &elements_[e]));
      elements_[e].mean_dilatation = mean_dilatation;
    }
    free_index_.assign(ndof_, 0);
    for (const auto& [dof, value] : p_.prescribed) free_index_[dof] = -1;
    for (int& f : free_index_)
      if (f == 0) f = nfree_++;
  }

  // The small-load response u = K(0)^-1 f_ext (tangent at the reference state).
  double LinearTipDisplacement() const {
    Eigen::VectorXd r;
    Eigen::SparseMatrix<double> K;
    double energy = 0.0;
    const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(ndof_);
    EXPECT_TRUE(Evaluate(u0, p_.external_force, &energy, &r, &K));
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(K);
    EXPECT_EQ(lu.info(), Eigen::Success);
    const Eigen::VectorXd du = lu.solve(-r);
    const int tip = free_index_[2 * tip_node_ + 1];
    return du(tip);
  }

 private:
  // Energy, residual and tangent over the free DOFs; false when an element inverts.
  bool Evaluate(const Eigen::VectorXd& u, const Eigen::VectorXd& f_ext, double* energy, Eigen::VectorXd* r_free,
                Eigen::SparseMatrix<double>* K) const {
    Eigen::VectorXd r = -f_ext;
    *energy = -f_ext.dot(u);
    std::vector<Eigen::Triplet<double>> triplets;
    for (size_t e = 0; e < elements_.size(); ++e) {
      const auto& tri = p_.mesh.triangles[e];
      T6Vector ue;
      for (int a = 0; a < kT6Nodes; ++a) ue.segment<2>(2 * a) = u.segment<2>(2 * tri[a]);
      T6Vector fe;
      T6Matrix Ke;
      if (!T6ForceAndTangent(elements_[e], p_.material, ue, &fe, &Ke)) return false;
      *energy += T6StrainEnergy(elements_[e], p_.material, ue);
      for (int a = 0; a < kT6Dofs; ++a) {
        const int ga = 2 * tri[a / 2] + a % 2;
        r(ga) += fe(a);
        if (free_index_[ga] < 0) continue;
        for (int b = 0; b < kT6Dofs; ++b) {
          const int gb = 2 * tri[b / 2] + b % 2;
          if (free_index_[gb] >= 0) triplets.emplace_back(free_index_[ga], free_index_[gb], Ke(a, b));
        }
      }
    }
    r_free->resize(nfree_);
    for (int g = 0; g < ndof_; ++g)
      if (free_index_[g] >= 0) (*r_free)(free_index_[g]) = r(g);
    K->resize(nfree_, nfree_);
    K->setFromTriplets(triplets.begin(), triplets.end());
    return true;
  }

  const RubberContactProblem& p_;
  int tip_node_;
  int ndof_ = 0;
  int nfree_ = 0;
  std::vector<T6ReferenceData> elements_;
  std::vector<int> free_index_;
};

// Element sizes of the refinement study, mm (each halving the last).
const double kSizes[] = {8.0, 4.0, 2.0, 1.0};

TEST(CookMembrane, TipDisplacementConvergesToThePublishedValue) {
  std::vector<double> tip;
  std::printf("    h [mm]  triangles  dofs    u_y(48,60) [mm]\n");
  for (double h : kSizes) {
    const CookModel m = MakeCookModel(h);
    tip.push_back(TipDisplacementOfModel(m));
    std::printf("    %5.1f  %9zu  %6zu  %.5f\n", h, m.problem.mesh.triangles.size(), 2 * m.problem.mesh.nodes_m.size(),
                tip.back());
  }
  const size_t n = tip.size();
  // Mesh-converged: the finest two meshes agree to 0.1 % (unstructured CGAL
  // meshes: the coarse ones need not approach monotonically).
  EXPECT_LT(std::abs(tip[n - 1] - tip[n - 2]), 1e-3 * tip[n - 1]);
  // And within 1 % of the published value, which is given to two digits
  // (6.9 mm: +-0.05 mm, 0.7 %) off F-bar curves that are themselves still
  // rising slowly at their finest meshes.
  EXPECT_NEAR(tip.back(), kReferenceTip, 0.01 * kReferenceTip);
  // Every mesh of the study, even 8 mm elements (2 across the loaded edge),
  // within 2.5 %: no locking at any size.
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(tip[i], kReferenceTip, 0.025 * kReferenceTip) << "h = " << kSizes[i];
}

// Locking of the quadratic triangle, measured on the small-load (linearised)
// response, which isolates the element from the nonlinear solver.
// Finding: the plain P2 element (volumetric term at the 6 Gauss points) is
// stiffer than the mean-dilatation P2/P0 element on coarse meshes (15 % with
// 16 mm elements) but the gap closes under refinement and does not grow with
// K/mu from 5e3 to 5e6: on these unstructured meshes P2 has enough
// divergence-free modes, so it does not lock in displacement (a P1 triangle
// would). The mean dilatation's gain is the pressure, not the deflection.
TEST(CookMembrane, PlainQuadraticElementIsStifferButDoesNotLock) {
  const CookModel coarse = MakeCookModel(16.0);
  // The harness is the model's discretisation: the model at 1e-4 of the load
  // responds linearly.
  {
    CookModel small = coarse;
    small.problem.external_force *= 1e-4;
    PlanarRubberContactModel model(small.problem);
    model.AdvanceTo(1.0, Log(Log::Level::kQuiet));
    const double linear = ElementHarness(coarse, /*mean_dilatation=*/true).LinearTipDisplacement();
    EXPECT_NEAR(model.displacement()(2 * coarse.tip_node + 1) / 1e-4, linear, 1e-3 * linear);
  }
  std::printf("    h [mm]  K/mu   u_y mean dilatation  u_y plain [mm, linearised]  plain/mixed\n");
  std::vector<double> ratio;
  for (double h : {16.0, 8.0, 2.0}) {
    for (double k_over_mu : {5e3, 5e6}) {
      CookModel m = h == 16.0 ? coarse : MakeCookModel(h);
      m.problem.material.bulk_modulus_Pa = k_over_mu * kMu;
      const double mixed = ElementHarness(m, /*mean_dilatation=*/true).LinearTipDisplacement();
      const double plain = ElementHarness(m, /*mean_dilatation=*/false).LinearTipDisplacement();
      std::printf("    %5.1f  %5.0e  %.5f              %.5f                      %.4f\n", h, k_over_mu, mixed, plain,
                  plain / mixed);
      ratio.push_back(plain / mixed);
    }
  }
  // Stiffer on the coarse mesh, the gap closing under refinement.
  EXPECT_LT(ratio[0], 0.9);
  EXPECT_GT(ratio[4], 0.98);
  EXPECT_LT(ratio[4], 1.0);
  // No locking: a thousandfold K changes the ratio by less than 0.1 %.
  for (size_t i = 0; i < ratio.size(); i += 2) EXPECT_NEAR(ratio[i + 1], ratio[i], 1e-3);
}

}  // namespace
}  // namespace simchair
