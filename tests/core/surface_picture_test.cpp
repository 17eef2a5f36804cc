// SurfacePictureSvg (core/surface_picture.h): the faces drawn are the outer
// faces of the wedges (a face two wedges share is not drawn) or the planar
// cells; each is one polygon through its corner and mid-side points, the
// cell with the largest value in the colour map's last colour; a missing
// field is an error.
#include "core/surface_picture.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace simchair::surface_picture_test {
namespace {

// Two quadratic wedges stacked along z (sharing the triangle at z = 1):
// corners (0,0), (1,0), (0,1) of the section, mid-side points between.
VtkUnstructuredGrid StackedWedges() {
  VtkUnstructuredGrid grid;
  const double section[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  // Points: layer z = 0, 1, 2 (corners and mid-side of the section), and the
  // vertical mid-edge points at z = 0.5 and 1.5.
  grid.points.resize(3 * 6 + 2 * 3, 3);
  for (int z = 0; z < 3; ++z)
    for (int k = 0; k < 6; ++k) grid.points.row(6 * z + k) << section[k][0], section[k][1], z;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 3; ++k) grid.points.row(18 + 3 * z + k) << section[k][0], section[k][1], z + 0.5;
  for (int z = 0; z < 2; ++z) {
    const int b = 6 * z, t = 6 * (z + 1), m = 18 + 3 * z;
    grid.cells.push_back({b, b + 1, b + 2, t, t + 1, t + 2, b + 3, b + 4, b + 5, t + 3, t + 4, t + 5, m, m + 1, m + 2});
    grid.cell_types.push_back(VtkCellType::kQuadraticWedge);
  }
  VtkField s{"von_Mises_Pa", Eigen::MatrixXd(2, 1)};
  s.values << 0.1e6, 0.9e6;
  grid.cell_data.push_back(s);
  return grid;
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SurfacePicture, DrawsTheOuterFacesOfTheWedges) {
  const VtkUnstructuredGrid grid = StackedWedges();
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
  VtkUnstructuredGrid grid;
  grid.points.resize(6, 3);
  grid.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0, 0, 0.5, 0.5, 0, 0, 0.5, 0;
  grid.cells = {{0, 1, 2, 3, 4, 5}};
  grid.cell_types = {VtkCellType::kQuadraticTriangle};
  grid.cell_data.push_back({"von_Mises_Pa", Eigen::MatrixXd::Constant(1, 1, 2e5)});
  EXPECT_EQ(SurfaceFaceCount(grid), 1);
  EXPECT_NO_THROW(SurfacePictureSvg(grid, "von_Mises_Pa", "one triangle"));
  EXPECT_THROW(SurfacePictureSvg(grid, "pressure_Pa", "no such field"), std::invalid_argument);
}

}  // namespace
}  // namespace simchair::surface_picture_test
