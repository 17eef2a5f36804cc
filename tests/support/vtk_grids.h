// Small VTK grids that the tests draw, mirror and read back: the unit corner
// triangle as one quadratic triangle, and a stack of quadratic wedges (that
// triangle swept along z, one wedge per unit of z), each cell with its von
// Mises stress.
#pragma once

#include <vector>

#include "core/vtk_writer.h"

namespace simchair::testing {

// Corners (0,0), (1,0), (0,1), then the mid-side points (VTK order).
inline constexpr double kUnitTriangle[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};

inline VtkUnstructuredGrid OneQuadraticTriangle(double von_mises_Pa) {
  VtkUnstructuredGrid g;
  g.points.resize(6, 3);
  for (int k = 0; k < 6; ++k) g.points.row(k) << kUnitTriangle[k][0], kUnitTriangle[k][1], 0.0;
  g.cells = {{0, 1, 2, 3, 4, 5}};
  g.cell_types = {VtkCellType::kQuadraticTriangle};
  g.cell_data.push_back({"von_Mises_Pa", Eigen::MatrixXd::Constant(1, 1, von_mises_Pa)});
  return g;
}

// One wedge per entry of von_mises_Pa, wedge k from z = k to k + 1; wedges
// next to each other share their triangle face (and its points).
inline VtkUnstructuredGrid QuadraticWedgeStack(const std::vector<double>& von_mises_Pa) {
  const int n = static_cast<int>(von_mises_Pa.size());
  VtkUnstructuredGrid g;
  // The section's six points at z = 0 .. n, then the three vertical mid-edge points per wedge.
  g.points.resize(6 * (n + 1) + 3 * n, 3);
  for (int z = 0; z <= n; ++z)
    for (int k = 0; k < 6; ++k) g.points.row(6 * z + k) << kUnitTriangle[k][0], kUnitTriangle[k][1], z;
  for (int z = 0; z < n; ++z)
    for (int k = 0; k < 3; ++k) g.points.row(6 * (n + 1) + 3 * z + k) << kUnitTriangle[k][0], kUnitTriangle[k][1], z + 0.5;
  VtkField vm{"von_Mises_Pa", Eigen::MatrixXd(n, 1)};
  for (int z = 0; z < n; ++z) {
    const int b = 6 * z, t = 6 * (z + 1), m = 6 * (n + 1) + 3 * z;
    g.cells.push_back({b, b + 1, b + 2, t, t + 1, t + 2, b + 3, b + 4, b + 5, t + 3, t + 4, t + 5, m, m + 1, m + 2});
    g.cell_types.push_back(VtkCellType::kQuadraticWedge);
    vm.values(z) = von_mises_Pa[static_cast<size_t>(z)];
  }
  g.cell_data.push_back(vm);
  return g;
}

}  // namespace simchair::testing
