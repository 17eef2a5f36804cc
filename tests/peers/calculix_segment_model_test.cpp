// The 3-D segment's CalculiX deck and .dat reader (peers/calculix_segment_model.h)
// without ccx: the deck's cards against the problem it was written from, its
// cap on the sphere, the reader's sign and its errors.
#include "peers/calculix_segment_model.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "core/error.h"
#include "fe/segment_problem.h"
#include "stages/rubber_stage.h"
#include "tests/fe/reference_hold_down_insert.h"

namespace simchair {
namespace {

SegmentRubberProblem SmallSegment(double head_length_m) {
  HoldDownRingParameters hd = testing::CoarseReferenceInsert();
  hd.friction = 0.5;
  const IndentationSetup setup = HoldDownInsertSetup(hd);
  SegmentOptions o;
  o.sweep.half_length_m = 0.02;
  o.sweep.layer_size_m = o.sweep.contact_layer_size_m = 0.01;
  o.head_length_m = head_length_m;
  return SegmentProblemFromSection(setup.problem, o);
}

// The data lines of the card that starts with `card` (up to the next card).
std::vector<std::string> CardLines(const std::string& deck, const std::string& card) {
  std::istringstream in(deck);
  std::string line;
  std::vector<std::string> lines;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '*') {
      inside = line.rfind(card, 0) == 0;
      continue;
    }
    if (inside) lines.push_back(line);
  }
  return lines;
}

TEST(CalculixSegmentModel, DeckHasTheProblemsElementsFacesSupportsAndACapOnTheSphere) {
  const SegmentRubberProblem p = SmallSegment(0.0);
  CalculixSegmentOptions o;
  o.friction = true;
  const std::string deck = CalculixSegmentInput(p, o);
  EXPECT_EQ(CardLines(deck, "*ELEMENT, TYPE=C3D15").size(), p.mesh.wedges.size());
  const auto faces = CardLines(deck, "*SURFACE, NAME=RUBBER_FREE");
  ASSERT_EQ(faces.size(), p.head->contact_faces.size());
  for (const std::string& f : faces) {
    // The contact faces are the wedges' quads: ccx's faces 3, 4, 5.
    const std::string face = f.substr(f.find('S'));
    EXPECT_TRUE(face == "S3" || face == "S4" || face == "S5") << f;
  }
  EXPECT_EQ(CardLines(deck, "*BOUNDARY").size(), p.prescribed.size() + 3);  // and the head's three
  const auto friction = CardLines(deck, "*FRICTION");
  ASSERT_EQ(friction.size(), 1u);
  EXPECT_EQ(std::stod(friction[0]), 0.5);
  // Every node of the cap between 0.85 R and R from the head's start centre, the outer ones on the sphere.
  const double R = p.head->head.radius_m;
  int on_sphere = 0;
  for (const std::string& line : CardLines(deck, "*NODE, NSET=HEAD")) {
    std::istringstream v(line);
    double id = 0.0, x = 0.0, y = 0.0, z = 0.0;
    char comma = 0;
    v >> id >> comma >> x >> comma >> y >> comma >> z;
    const double r = (Eigen::Vector3d(x, y, z) - p.head->start_centre_m).norm();
    EXPECT_GT(r, 0.85 * R * (1.0 - 1e-9));
    EXPECT_LT(r, R * (1.0 + 1e-9));
    if (std::abs(r - R) < 1e-9 * R) ++on_sphere;
  }
  EXPECT_GT(on_sphere, 0);
}

TEST(CalculixSegmentModel, RejectsACapsuleHeadAndBadIncrements) {
  EXPECT_THROW(CalculixSegmentInput(SmallSegment(0.01), {}), InputError);
  CalculixSegmentOptions o;
  o.increments = 0;
  EXPECT_THROW(CalculixSegmentInput(SmallSegment(0.0), o), InputError);
}

TEST(CalculixSegmentModel, ReadsMinusTheHeadsReactionPerTimeAndFailsWithoutOne) {
  const std::string dat =
      " total force (fx,fy,fz) for set HEAD and time  0.5000000E+00\n\n"
      "        1.000000E+00 -2.000000E+02  3.000000E+00\n"
      " total force (fx,fy,fz) for set HEAD and time  0.1000000E+01\n\n"
      "        2.000000E+00 -4.000000E+02  6.000000E+00\n";
  const CalculixSegmentCurve c = ParseCalculixSegment(dat);
  ASSERT_EQ(c.time.size(), 2u);
  EXPECT_DOUBLE_EQ(c.time[1], 1.0);
  EXPECT_DOUBLE_EQ(c.force_N[0].y(), 200.0);
  EXPECT_DOUBLE_EQ(c.force_N[1].x(), -2.0);
  EXPECT_THROW(ParseCalculixSegment("no force here\n"), SolverError);
  EXPECT_THROW(ParseCalculixSegment(" total force (fx,fy,fz) for set HEAD and time  0.5\n\n  nan x y\n"),
               SolverError);
}

}  // namespace
}  // namespace simchair
