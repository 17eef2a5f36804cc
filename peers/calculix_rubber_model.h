// A rubber indentation model (rubber_stage.h: the hold-down insert of paper
// Figs. 7-8, the guide-ring cushion of Figs. 13-14) as a CalculiX 2.20 input
// deck on the SAME mesh, so that `ccx` checks simchair's force curves
// independently (docs/rubber-model.md, "CalculiX peer"):
//
//  - rubber: the same 6-node triangles as CPE6 (ccx expands every plane-strain
//    element into a 15-node wedge C3D15 of the thickness given on *SOLID
//    SECTION, with the out-of-plane motion suppressed; full integration, no
//    mean-dilatation or hybrid remedy), *HYPERELASTIC NEO HOOKE or
//    MOONEY-RIVLIN with D1 = 2/K (the very energy of hyperelastic_material.h);
//  - supports: every prescribed DOF of the problem (bonded base / tube,
//    symmetry line) as a zero *BOUNDARY;
//  - indenter: a thin steel ring sector of 8-node quadrilaterals (CPE8) whose
//    outer arc is the rigid circle (mid-side nodes on the circle); EVERY node
//    of it is driven by *BOUNDARY (a rigid translation c_0 -> c_1 ramped over
//    the step), so it is exactly rigid and the contact force is minus the sum
//    of its reactions (*NODE PRINT, TOTALS=ONLY, every increment);
//  - contact: *CONTACT PAIR, TYPE=SURFACE TO SURFACE (mortar-like integration
//    over the slave faces), slave = the rubber's free edges, master = the
//    indenter arc, linear penalty PRESSURE-OVERCLOSURE=LINEAR; optional
//    *FRICTION (mu of the installation, a stick slope);
//  - *STEP, NLGEOM, *STATIC; the largest ccx increment 1/(2n) (with 1/n ccx
//    fails near 25 % depth, "too many cutbacks"), ccx cutting back by itself
//    below that; the forces are resampled at the n points i/n (local quadratic).
//
// Nodes are numbered from 1 in mesh order, the indenter's after the rubber's.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "fe/indentation.h"

namespace simchair {

struct CalculixRubberOptions {
  int increments = 10;                   // n: the step is split into n equal increments
  int substeps = 2;                      // ccx increments per output interval at least (largest 1/(substeps n))
  double thickness_m = 0.0;              // CPE6 thickness; 0: the smallest contact edge
  double normal_penalty_Pa_per_m = 0.0;  // PRESSURE-OVERCLOSURE=LINEAR slope; 0: 1000 mu / h_c
  bool friction = false;                 // *FRICTION with the setup's mu (if mu > 0)
  double stick_slope_Pa_per_m = 0.0;     // *FRICTION stick slope; 0: normal penalty / 10
  double indenter_half_angle_deg = 75.0; // the arc spans this either side of the approach direction
};

// Throws InputError when the setup has no circular indenter or options are bad.
std::string CalculixIndentationInput(const IndentationSetup& setup, const CalculixRubberOptions& options);

// The defaults that CalculixIndentationInput fills in (for the documentation).
double CalculixThickness_m(const IndentationSetup& setup, const CalculixRubberOptions& options);
double CalculixNormalPenalty_Pa_per_m(const IndentationSetup& setup, const CalculixRubberOptions& options);

// The force of the rubber on the indenter per time point, converted like
// IndentationCurve::force_N (whole part, model axes, per-metre x effective
// length, doubled and x = 0 for a half model).
struct CalculixIndentationCurve {
  std::vector<double> time;              // ccx step time in (0, 1]
  std::vector<double> depth_m;           // time x max depth
  std::vector<Eigen::Vector2d> force_N;
};

// Parses the "total force ... for set INDENTER" blocks of a .dat text. Throws
// SolverError when there is none or a value does not parse.
CalculixIndentationCurve ParseCalculixIndentation(std::string_view dat_text, const IndentationSetup& setup,
                                                  const CalculixRubberOptions& options);

// Writes the deck, runs ccx in work_dir (calculix_beam_model.h RunCalculix)
// and parses the result. Throws SolverError when ccx fails or stops early
// before the end of the step; the message says how far it came.
CalculixIndentationCurve RunCalculixIndentation(const IndentationSetup& setup, const CalculixRubberOptions& options,
                                                const std::string& work_dir);

}  // namespace simchair
