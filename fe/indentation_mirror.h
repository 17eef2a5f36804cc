// The mirror image y -> -y of a planar indentation, for a model whose rubber
// section and indenter path are the mirror images of another's: the guide-ring
// cushion approached at offset +e and at -e (the generated section is the
// annular sector about the first-contact direction, the arm moves along -x,
// so reflecting across the tube's horizontal axis maps one problem onto the
// other, friction included). The rubber stage solves one of such a pair and
// writes the other as its mirror: exact for the continuum and for the
// discrete model (the mirror mesh), where two independent meshes would differ
// by their discretisation (0.05 % at 30 % depth on the reference).
#pragma once

#include "core/vtk_writer.h"
#include "fe/indentation.h"

namespace simchair {

// Force y components negated (F_x, depths, contact widths and counts kept).
IndentationCurve MirroredAcrossXAxis(const IndentationCurve& curve);

// Points and every 3-column point or cell field (vectors: displacement) with
// y negated; the cells' node order reversed so that they stay
// counter-clockwise (VTK's orientation), scalar fields kept.
VtkUnstructuredGrid MirroredAcrossXAxis(const VtkUnstructuredGrid& grid);

// The same for any orthogonal map Q of the plane (z kept): a rotation keeps
// the cells' order, a reflection (det Q < 0) reverses it.
VtkUnstructuredGrid TransformedInPlane(const VtkUnstructuredGrid& grid, const Eigen::Matrix2d& Q);

}  // namespace simchair
