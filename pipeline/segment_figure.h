// The paper's Fig. 8 in a run's report: the hold-down insert's 3-D segment
// ([hold_down_ring.model] dimension = 3), deformed, coloured by von Mises,
// where the paper shows it -- the grip rotated through phi = -7.4 deg in the
// nominal state, which presses the head lever x (contact angle - phi) into
// the insert (the same depth as tests/pipeline/reference_run_regression_test's
// statement 6). Drawn from the rubber stage's own .pvd/.vtu pictures (the
// nearest in depth; the stage does not know where the ring sits), so that the
// figure says which depth it shows.
#pragma once

#include <filesystem>
#include <string>

#include "core/installation.h"

namespace simchair {

struct SegmentFigure {
  double phi_deg = -7.4;
  double depth_m = 0.0;           // the depth phi presses the insert (<= 0: not in contact)
  double picture_depth_m = 0.0;   // of the stage's picture drawn
  std::string picture_file;       // that picture's .vtu, relative to the rubber folder
  std::string svg;                // empty when there is nothing to draw: `note` says why
  std::string note;
};

// From the rubber stage's folder of a run; reads hold_down_insert.pvd and
// the .vtu it names. Files that are there but unreadable are an InputError.
SegmentFigure Fig8SegmentFigure(const Installation& installation, const std::filesystem::path& rubber_dir,
                                double phi_deg = -7.4);

}  // namespace simchair
