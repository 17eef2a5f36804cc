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

void NegateY(std::vector<VtkField>* fields) {
  for (VtkField& f : *fields)
    if (f.values.cols() == 3) f.values.col(1) = -f.values.col(1);
}

}  // namespace

VtkUnstructuredGrid MirroredAcrossXAxis(const VtkUnstructuredGrid& grid) {
  VtkUnstructuredGrid m = grid;
  m.points.col(1) = -m.points.col(1);
  for (size_t i = 0; i < m.cells.size(); ++i) m.cells[i] = Reversed(grid.cells[i], grid.cell_types[i]);
  NegateY(&m.point_data);
  NegateY(&m.cell_data);
  return m;
}

}  // namespace simchair
