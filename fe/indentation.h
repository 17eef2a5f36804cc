// A rigid indenter pressed into a rubber cross-section, increment by
// increment: the force-depth (and contact-width) curve of the hold-down
// ring's insert (paper Figs. 7-9) and of the guide ring's cushion (Figs. 10,
// 13, 14) from an indentation model (indentation_model.h; today the 2-D
// large-strain contact model, planar_rubber_contact_model.h).
//
// Pure: a problem in, a curve out; what to do with each converged state (the
// stage writes a .vtu of it) is the caller's observer. How an installation's
// insert and cushion become an IndentationSetup is the rubber stage's
// (stages/rubber_stage.h).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/log.h"
#include "fe/indentation_model.h"
#include "fe/planar_rubber_contact_model.h"
#include "fe/segment_problem.h"

namespace simchair {

// How the depth steps are chosen (docs/rubber-model.md "Load stepping and
// table rows"). Adaptive: every converged state is a row; a step grows x1.5
// after an easy increment and shrinks after a hard one (Newton iterations),
// halves after a failed one, and is never longer than the rows need for
// linear interpolation within `interpolation_tolerance` of the curve (from
// the curvature of the last three rows) nor than `max_growth` x the depth
// reached, with a row at `first_row_depth_m`; the requested increments are
// the first guess and the longest step (1/n of the depth). Fixed: rows at
// exactly i/n of the depth (cut back internally; for comparisons with peers
// that report there).
struct IndentationStepping {
  bool adaptive = false;
  double first_row_depth_m = 0.0;           // 0: none (the first step is 1/n)
  double interpolation_tolerance = 2e-3;    // relative, of the force between two rows
  double max_growth = 0.15;                 // step <= this x the depth reached
  int easy_iterations = 8;                  // grow after at most this many Newton iterations
  int hard_iterations = 20;                 // shrink after more
  double min_step = 1e-4;                   // of the depth: below it the rubber cannot go on
  // Set by another thread to stop before the next increment with Cancelled
  // (core/error.h; Ctrl-C from Python, issue 31). No result depends on it.
  const std::atomic<bool>* cancel = nullptr;
};

// One indentation model ready to run: the problem, how far and where.
struct IndentationSetup {
  std::string name;                      // "hold_down_insert", "guide_ring_cushion_offset_0"
  RubberContactProblem problem;          // the planar model's (dimension 2)
  double max_depth_m = 0.0;              // depth at s = 1
  Eigen::Vector2d approach = Eigen::Vector2d(0.0, -1.0);  // unit, direction the indenter moves
  double effective_length_m = 1.0;       // plane strain: force per metre times this
  bool half_model = false;               // symmetric half: forces and width doubled
  // Rotates the model's axes into the section's, in which the curve's forces
  // (and the pictures) are given: a model set up turned, e.g. the cushion's
  // symmetric half with its symmetry line on x = 0 (stages/rubber_stage.cpp).
  Eigen::Matrix2d R_section_model = Eigen::Matrix2d::Identity();
  IndentationStepping stepping;
  double rubber_thickness_m = 0.0;       // for the error message of a stop (depth / thickness)
  // Dimension 3 (the hold-down insert): the section swept over the half
  // segment, mirrored about its symmetry plane in the curve (forces x 2 and
  // x half_model's 2, no effective length).
  SegmentOptions segment;
};

struct IndentationCurve {
  std::vector<double> depth_m;
  std::vector<Eigen::Vector3d> force_N;  // of the rubber on the indenter, whole part, model axes (planar: z = 0)
  std::vector<double> contact_width_m;   // chord of the contact zone across the approach
  int newton_iterations = 0;
  int cutbacks = 0;
  int elements = 0;
};

// Called with each converged state: increment 0 (undeformed) .. increments,
// its depth in m, and the model in that state.
using IndentationObserver = std::function<void(int increment, double depth_m, const IndentationModel& model)>;

// The model of `dimension` (the installation's [*.model] dimension): 2, the
// planar section of setup.problem; 3, its 3-D segment (setup.segment,
// SegmentProblemFromSection). Constructing it checks its mesh and that
// the indenter starts clear of the rubber (InputError); verbose logging turns
// on Newton's own log. Any other dimension: InputError.
inline constexpr int kPlanarIndentationDimension = 2, kSolidIndentationDimension = 3;
std::unique_ptr<IndentationModel> MakeIndentationModel(const IndentationSetup& setup, int dimension,
                                                       const Log& log);
PlanarRubberContactModel PlanarIndentationModel(const IndentationSetup& setup, const Log& log);

// Runs the indentation to max depth, `increments` the first guess of the
// number of steps (setup.stepping). Throws SolverError naming the setup, the
// depth reached, the most distorted element and what to change when the
// rubber cannot go on (the step below stepping.min_step).
IndentationCurve SolveIndentation(const IndentationSetup& setup, IndentationModel& model, int increments,
                                  const Log& log, const IndentationObserver& observer = {});
// The same on the planar model (MakeIndentationModel, dimension 2).
IndentationCurve RunIndentation(const IndentationSetup& setup, int increments, const Log& log,
                                const IndentationObserver& observer = {});

// The setup on the whole section (meshes/whole_section_mesh.h) instead of its
// symmetric half: the same indenter, obstacles and contact, the supports and
// contact edges from the whole mesh's edges, forces no longer doubled; for a
// load that breaks the section's symmetry (TurnedAboutPivot, a sweep about an
// oblique axis). Throws InputError for a setup that is not a half model.
IndentationSetup OnWholeSection(const IndentationSetup& half);

// The indenter on the arc about `pivot_m` (model axes) instead of the
// straight approach, turning with it (IndenterLoading::rotation_rad): the
// hanger head on the grip turned about A by phi, as the paper loads its 3-D
// insert ("connected to a very stiff beam mounted at the theoretical point of
// rotation A"). The arc starts where the approach does and along it (the
// pivot must lie across the approach from the start: |(c_0 - A) . approach|
// <= 1e-9 |c_0 - A|), and reaches max_depth along the approach at s = 1, so
// that the curve's depth is still the advance along the insert's normal; the
// centre drifts towards A by |c_0 - A| (1 - cos theta) (0.7 mm for 16 mm on
// 180 mm). Throws InputError for a half model, a pivot not across the
// approach, or a depth not below |c_0 - A|.
IndentationSetup TurnedAboutPivot(const IndentationSetup& whole, const Eigen::Vector2d& pivot_m);

// Curves with their own rows on common rows (a grid table over several
// models, e.g. the cushion's approach offsets): the union of their depths,
// each curve read linearly there. The rows added to a curve lie on its chords,
// so the table read linearly is each curve read linearly, exactly. All curves
// must start at 0 and end at the same depth.
std::vector<IndentationCurve> OnCommonRows(const std::vector<IndentationCurve>& curves);

}  // namespace simchair
