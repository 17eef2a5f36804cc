// The whole cross-section mesh from the mesh of its symmetric half
// (rubber_section_mesh.h; the half lies in x >= 0 with its symmetry edges on
// x = 0): the half and its mirror image x -> -x, joined along the symmetry
// line. A model that loses the section's symmetry -- the hanger head turned
// about A (the paper's loading of its 3-D insert), the segment swept along
// the ring's arc about an axis oblique to the section -- needs the whole
// section; mirroring the half keeps the discretisation symmetric, so that a
// symmetric load gives the half model's forces (x 2) to round-off and a load
// turned the other way gives the mirror image.
#pragma once

#include "meshes/rubber_section_mesh.h"

namespace simchair {

// Throws InputError if the half has no symmetry edge or a symmetry edge's
// node off x = 0, or a node at x < 0. The joined nodes are the half's; the
// mirrored triangles are re-ordered counter-clockwise; the symmetry edges
// disappear (interior), every other edge appears twice with its kind.
TriangleMesh6 WholeSectionFromHalf(const TriangleMesh6& half);

}  // namespace simchair
