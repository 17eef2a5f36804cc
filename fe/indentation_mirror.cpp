#include "fe/indentation_mirror.h"

#include <stdexcept>
#include <utility>

namespace simchair {

IndentationCurve MirroredAcrossXAxis(const IndentationCurve& curve) {
  IndentationCurve m = curve;
  for (Eigen::Vector3d& f : m.force_N) f.y() = -f.y();
  return m;
}

namespace {

// Reverses the orientation of one cell (a reflection turns counter-clockwise
// into clockwise): corners 0 2 1, the mid-sides of 02, 21, 10.
std::vector<int> Reversed(const std::vector<int>& c, VtkCellType type) {
  switch (type) {
    case VtkCellType::kLine: return {c[1], c[0]};
    case VtkCellType::kTriangle: return {c[0], c[2], c[1]};
    case VtkCellType::kQuadraticTriangle: return {c[0], c[2], c[1], c[5], c[4], c[3]};
    case VtkCellType::kQuadraticWedge: break;
  }
  throw std::logic_error("MirroredAcrossXAxis: a planar grid has no wedges");
}

void Transform(std::vector<VtkField>* fields, const Eigen::Matrix2d& Q) {
  for (VtkField& f : *fields)
    if (f.values.cols() == 3) f.values.leftCols<2>() = (f.values.leftCols<2>() * Q.transpose()).eval();
}

}  // namespace

VtkUnstructuredGrid TransformedInPlane(const VtkUnstructuredGrid& grid, const Eigen::Matrix2d& Q) {
  VtkUnstructuredGrid m = grid;
  m.points.leftCols<2>() = (grid.points.leftCols<2>() * Q.transpose()).eval();
  if (Q.determinant() < 0.0)
    for (size_t i = 0; i < m.cells.size(); ++i) m.cells[i] = Reversed(grid.cells[i], grid.cell_types[i]);
  Transform(&m.point_data, Q);
  Transform(&m.cell_data, Q);
  return m;
}

VtkUnstructuredGrid MirroredAcrossXAxis(const VtkUnstructuredGrid& grid) {
  return TransformedInPlane(grid, Eigen::Vector2d(1.0, -1.0).asDiagonal());
}

}  // namespace simchair
