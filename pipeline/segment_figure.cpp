#include "pipeline/segment_figure.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/surface_picture.h"
#include "core/vtk_reader.h"

namespace simchair {

namespace {

std::string Millimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f mm", 1e3 * m);
  return text;
}

}  // namespace

SegmentFigure Fig8SegmentFigure(const Installation& installation, const std::filesystem::path& rubber_dir,
                                double phi_deg) {
  const HoldDownRingParameters& hd = installation.hold_down_ring;
  SegmentFigure fig;
  fig.phi_deg = phi_deg;
  fig.depth_m = hd.lever_m * (hd.contact_angle_rad - phi_deg * std::numbers::pi / 180.0);
  if (hd.model.dimension != RubberModelControls::kSolidDimension) {
    fig.note = "the insert is computed as a 2-D section ([hold_down_ring.model] dimension = 2)";
    return fig;
  }
  if (!(fig.depth_m > 0.0)) {
    fig.note = "the insert is not in contact at this phi in the nominal state (first contact at " +
               std::to_string(hd.contact_angle_rad * 180.0 / std::numbers::pi) + " deg)";
    return fig;
  }
  const std::filesystem::path pvd = rubber_dir / "hold_down_insert.pvd";
  if (!std::filesystem::exists(pvd)) {
    fig.note = "no pictures of the 3-D segment in " + rubber_dir.string();
    return fig;
  }
  const std::vector<PvdEntry> pictures = ReadPvd(pvd);
  const PvdEntry* nearest = nullptr;
  for (const PvdEntry& p : pictures)
    if (!nearest || std::abs(p.time - fig.depth_m) < std::abs(nearest->time - fig.depth_m)) nearest = &p;
  if (!nearest) {
    fig.note = pvd.string() + " lists no pictures";
    return fig;
  }
  fig.picture_depth_m = nearest->time;
  fig.picture_file = nearest->vtu_file.string();
  const VtkUnstructuredGrid grid = ReadVtu(rubber_dir / nearest->vtu_file);
  // Looking at the symmetry plane through the head's centre (z = 0; the
  // segment's half extends to +z), from above the insert's surface.
  SurfaceView view;
  view.towards_eye = Eigen::Vector3d(0.55, 0.45, -0.70);
  // The half section (straight sweep) has x >= 0: a quarter of the segment;
  // the whole section (swept along the arc) half of it.
  const bool whole_section = grid.points.rows() > 0 && grid.points.col(0).minCoeff() < -1e-9;
  char title[160];
  std::snprintf(title, sizeof title, "3-D insert segment (%s), phi = %.1f deg: pressed %s, picture at %s",
                whole_section ? "half" : "a quarter", phi_deg, Millimetres(fig.depth_m).c_str(),
                Millimetres(fig.picture_depth_m).c_str());
  fig.svg = SurfacePictureSvg(grid, "von_Mises_Pa", title, view);
  return fig;
}

}  // namespace simchair
