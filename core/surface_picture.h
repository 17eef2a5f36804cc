// A picture (SVG) of a deformed FE grid's outer surface coloured by a cell
// field, as the paper's Fig. 8 shows the 3-D insert segment with its von
// Mises stress: the boundary faces of quadratic wedges (or the cells of a
// planar grid of quadratic triangles), each drawn through its corner and
// mid-side points, in an orthographic view and back to front (painter's
// order), with a colour bar in MPa. For looking, not for measuring: the
// numbers are in the .vtu, which ParaView opens.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/vtk_writer.h"

namespace simchair {

struct SurfaceView {
  Eigen::Vector3d towards_eye = Eigen::Vector3d(0.55, 0.45, 0.70);   // from the grid towards the viewer
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();                     // drawn upwards
  int width_px = 720, height_px = 480;
};

// The SVG text. `cell_field`: the name of a one-component cell field in Pa
// (e.g. "von_Mises_Pa"); throws std::invalid_argument if the grid has none
// of that name or no faces to draw.
std::string SurfacePictureSvg(const VtkUnstructuredGrid& grid, const std::string& cell_field,
                              const std::string& title, const SurfaceView& view = {});

// The faces drawn (for the tests): boundary faces of the wedges, planar cells.
int SurfaceFaceCount(const VtkUnstructuredGrid& grid);

}  // namespace simchair
