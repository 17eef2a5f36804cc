// What a rubber indentation model is to the curve that drives it
// (fe/indentation.h): a rubber part pressed by a rigid indenter along one load
// factor s in [0, 1] (the depth s x the setup's max depth), advanced from one
// converged state to the next. The implementations: the 2-D section of the
// hold-down ring's insert (paper Fig. 8) and of the guide ring's cushion
// (Fig. 14), plane strain or axisymmetric (planar_rubber_contact_model.h),
// and the insert's 3-D segment (segment_rubber_contact_model.h, issue 30).
// Forces are 3-vectors in the model's axes, z = 0 for a planar model, so that
// the curve and its tables need not know which.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/log.h"
#include "core/vtk_writer.h"

namespace simchair {

struct IncrementReport {
  double load_factor = 0.0;
  int newton_iterations = 0;
  int chord_steps = 0;                              // of them with an earlier tangent (NewtonOptions)
  int cutbacks = 0;
  int augmentations = 0;
  std::vector<double> last_residual_norms;          // of the final Newton solve
};

// The element of the current state whose Gauss points are stretched most
// unevenly (largest ratio of the principal stretches): where the rubber is
// squeezed out or locks when the indentation cannot go on.
struct ElementDistortion {
  int element = -1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();   // its centroid, deformed, model axes
  double stretch_ratio = 1.0;                             // lambda_max / lambda_min
  double min_jacobian = 1.0;                              // smallest det F of its Gauss points
};

class IndentationModel {
 public:
  virtual ~IndentationModel() = default;

  // From the current converged state to s = target, with automatic cutback.
  // Throws SolverError when even the smallest step fails (state unchanged).
  virtual IncrementReport AdvanceTo(double target, const Log& log) = 0;
  // One attempt from the current converged state to s = target, no cutback:
  // true with the state there, or false with the state unchanged.
  virtual bool TryAdvanceTo(double target, IncrementReport* report, const Log& log) = 0;

  // Of the current converged state.
  virtual double load_factor() const = 0;
  // Force of the rubber on the indenter (N), model axes: a planar model's per
  // metre of section (plane strain) or of the whole ring (axisymmetric).
  virtual Eigen::Vector3d IndenterForce_N() const = 0;
  // The chord of the contact zone across the unit `approach` (m): the points
  // pressed beyond the contact's smoothing; `mirrored`: the model is one
  // symmetric half about the plane through the approach, the chord doubled
  // from its widest side.
  virtual double ContactWidth_m(const Eigen::Vector3d& approach, bool mirrored) const = 0;
  virtual VtkUnstructuredGrid DeformedGrid() const = 0;   // for ParaView: fields per cell and point
  virtual ElementDistortion MostDistortedElement() const = 0;
  virtual double Volume() const = 0;            // current (a planar model's: area per m, or volume)
  virtual double ReferenceVolume() const = 0;
  virtual int elements() const = 0;
  // 2: a planar section (forces per metre, times the setup's effective
  // length); 3: a solid (forces of the model itself).
  virtual int dimension() const = 0;
};

}  // namespace simchair
