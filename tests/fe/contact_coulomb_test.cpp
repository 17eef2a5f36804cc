// Coulomb check (sliding block): a rubber block bonded on its base is pressed
// by a rigid flat that then slides far sideways. Where the surface slips the
// tangential traction is mu x pressure, opposing the sliding; with the whole
// contact slipping the tangential force on the flat is mu x its normal force.
#include <gtest/gtest.h>

#include <cmath>

#include "fe/planar_rubber_contact_model.h"

namespace simchair::contact_coulomb_test {
namespace {

TEST(ContactCoulomb, SlidingBlockTransmitsMuTimesTheNormalForce) {
  const double W = 0.02, H = 0.01, mu = 0.4;
  RubberProfile profile;
  profile.vertices_m = {{-0.5 * W, 0.0}, {0.5 * W, 0.0}, {0.5 * W, H}, {-0.5 * W, H}};
  profile.edge_kinds = {ProfileEdgeKind::kBonded, ProfileEdgeKind::kFree, ProfileEdgeKind::kFree,
                        ProfileEdgeKind::kFree};
  MeshSizing s;
  s.element_size_m = H / 3.0;
  s.contact_element_size_m = H / 3.0;
  RubberContactProblem p;
  p.mesh = MeshRubberSection(profile, s);
  p.material = HyperelasticMaterial{0.4e6, 0.0, 0.8e9};
  IndenterLoading ind;
  ind.indenter.shape = RigidIndenter::Shape::kFlat;
  ind.indenter.face_normal = Eigen::Vector2d(0.0, -1.0);  // steel above y = H
  ind.start_centre_m = Eigen::Vector2d(0.0, H);
  // Press 0.5 mm and slide 3 mm: the lateral motion dwarfs the elastic stick range.
  ind.end_centre_m = Eigen::Vector2d(0.003, H - 0.0005);
  ind.contact = ContactParameters{3.0 * 1.2e6 / s.contact_element_size_m * 10.0, 3.6e10, mu, 0.0};
  ind.penetration_tolerance_m = 1e-7;
  ApplyProfileEdgeKinds(&p, &ind);
  p.indenter = ind;
  PlanarRubberContactModel model(p);
  for (int i = 1; i <= 10; ++i) model.AdvanceTo(i / 10.0, Log(Log::Level::kQuiet));
  int active = 0, slipping = 0;
  for (const auto& st : model.ContactStates()) {
    if (st.pressure_Pa <= 0.0) continue;
    ++active;
    if (!st.slipping) continue;
    ++slipping;
    EXPECT_NEAR(std::abs(st.tangential_traction_Pa), mu * st.pressure_Pa, 1e-9 * st.pressure_Pa);
    // The flat moves +x over the rubber: friction on the rubber points +x too
    // (t = n rotated +90 deg = (1, 0) for n = (0, -1)), i.e. tau > 0.
    EXPECT_GT(st.tangential_traction_Pa, 0.0);
  }
  ASSERT_GT(active, 4);
  EXPECT_EQ(slipping, active);
  const Eigen::Vector2d f = model.IndenterForce_N().head<2>();  // of the rubber on the flat
  ASSERT_GT(f.y(), 0.0);
  EXPECT_NEAR(-f.x() / f.y(), mu, 1e-6);
}

}  // namespace
}  // namespace simchair::contact_coulomb_test
