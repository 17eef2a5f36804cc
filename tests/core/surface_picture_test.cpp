// SurfacePictureSvg (core/surface_picture.h): the faces drawn are the outer
// faces of the wedges (a face two wedges share is not drawn) or the planar
// cells; each is one polygon through its corner and mid-side points, the
// cell with the largest value in the colour map's last colour; a missing
// field is an error.
#include "core/surface_picture.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/support/vtk_grids.h"

namespace simchair::surface_picture_test {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SurfacePicture, DrawsTheOuterFacesOfTheWedges) {
  // Two wedges along z, sharing the triangle at z = 1.
  const VtkUnstructuredGrid grid = testing::QuadraticWedgeStack({0.1e6, 0.9e6});
  EXPECT_EQ(SurfaceFaceCount(grid), 8);   // 2 x 5 faces, the shared triangle twice less
  const std::string svg = SurfacePictureSvg(grid, "von_Mises_Pa", "two wedges & a <test>");
  EXPECT_EQ(Count(svg, "<polygon"), 8);
  // Triangles through 6 points, quadrilaterals through 8.
  EXPECT_EQ(Count(svg, "<polygon points=\""), 8);
  EXPECT_NE(svg.find("#fde725"), std::string::npos);   // the 0.9 MPa wedge: the map's top colour
  EXPECT_NE(svg.find("#440154"), std::string::npos);   // the 0.1 MPa wedge: its bottom
  EXPECT_NE(svg.find("two wedges &amp; a &lt;test&gt;"), std::string::npos);
  EXPECT_NE(svg.find("von_Mises in MPa"), std::string::npos);
  EXPECT_NE(svg.find(">0.9<"), std::string::npos);   // the bar's top label, MPa
}

TEST(SurfacePicture, PlanarCellsAreDrawnEach) {
  const VtkUnstructuredGrid grid = testing::OneQuadraticTriangle(2e5);
  EXPECT_EQ(SurfaceFaceCount(grid), 1);
  EXPECT_NO_THROW(SurfacePictureSvg(grid, "von_Mises_Pa", "one triangle"));
  EXPECT_THROW(SurfacePictureSvg(grid, "pressure_Pa", "no such field"), std::invalid_argument);
}

}  // namespace
}  // namespace simchair::surface_picture_test
