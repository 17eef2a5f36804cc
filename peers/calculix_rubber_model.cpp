#include "peers/calculix_rubber_model.h"
#include "peers/calculix_dat_forces.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "peers/calculix_beam_model.h"

namespace simchair {
namespace {

// Smallest end-to-end length of the contact (free) edges: the contact element size.
double SmallestContactEdge_m(const IndentationSetup& setup) {
  const TriangleMesh6& mesh = setup.problem.mesh;
  double h = 1e300;
  for (int e : setup.problem.indenter->contact_edges) {
    const auto& nodes = mesh.boundary[static_cast<size_t>(e)].nodes;
    h = std::min(h, (mesh.nodes_m[static_cast<size_t>(nodes[2])] - mesh.nodes_m[static_cast<size_t>(nodes[0])]).norm());
  }
  return h;
}

void RequireCircle(const IndentationSetup& setup) {
  if (!setup.problem.indenter || setup.problem.indenter->indenter.shape != RigidIndenter::Shape::kCircle)
    throw InputError(setup.name + ": the CalculiX peer model takes a circular rigid indenter only");
  if (setup.problem.kinematics != PlanarKinematics::kPlaneStrain)
    throw InputError(setup.name + ": the CalculiX peer model is written for plane strain only");
}


}  // namespace

double CalculixThickness_m(const IndentationSetup& setup, const CalculixRubberOptions& options) {
  RequireCircle(setup);
  return options.thickness_m > 0.0 ? options.thickness_m : SmallestContactEdge_m(setup);
}

double CalculixNormalPenalty_Pa_per_m(const IndentationSetup& setup, const CalculixRubberOptions& options) {
  RequireCircle(setup);
  // Penetration ~ p / K: with p of a few mu, 1000 mu / h_c keeps it below
  // 1 % of h_c, i.e. far below the depth resolution that matters at 5 %.
  return options.normal_penalty_Pa_per_m > 0.0
             ? options.normal_penalty_Pa_per_m
             : 1000.0 * setup.problem.material.ShearModulus_Pa() / SmallestContactEdge_m(setup);
}

// Long function: the CalculiX deck, card by card in the order ccx reads it
// (nodes, elements, sets, material, contact, steps); split, a reader would
// follow one deck through ten functions.
std::string CalculixIndentationInput(const IndentationSetup& setup, const CalculixRubberOptions& options) {
  RequireCircle(setup);
  if (options.increments < 1 || options.substeps < 1)
    throw InputError("CalculiX rubber model: increments = " + std::to_string(options.increments) + ": expected >= 1");
  if (!(options.indenter_half_angle_deg > 0.0 && options.indenter_half_angle_deg < 180.0))
    throw InputError("CalculiX rubber model: indenter half angle " + std::to_string(options.indenter_half_angle_deg) +
                     " deg: expected in (0, 180)");
  const RubberContactProblem& p = setup.problem;
  const TriangleMesh6& mesh = p.mesh;
  const IndenterLoading& ind = *p.indenter;
  const double h_c = SmallestContactEdge_m(setup);
  const double thickness = CalculixThickness_m(setup, options);
  const double penalty = CalculixNormalPenalty_Pa_per_m(setup, options);
  const double R = ind.indenter.radius_m;

  std::ostringstream out;
  out.precision(12);  // ccx reads at most 20 characters per number
  out << "** simchair " << setup.name << ": plane-strain rubber indentation (peers/calculix_rubber_model.h)\n";
  out << "*NODE, NSET=NRUBBER\n";
  const int n_rubber = static_cast<int>(mesh.nodes_m.size());
  for (int i = 0; i < n_rubber; ++i)
    out << i + 1 << ", " << mesh.nodes_m[static_cast<size_t>(i)].x() << ", " << mesh.nodes_m[static_cast<size_t>(i)].y()
        << ", 0\n";

  // Indenter: a ring sector R - w .. R, 3 node rows (inner, middle, outer),
  // 2 m + 1 node columns over the angle; quadratic quads of about h_c / 2 along the arc.
  const Eigen::Vector2d c0 = ind.start_centre_m;
  const double theta_a = std::atan2(setup.approach.y(), setup.approach.x());
  const double beta = options.indenter_half_angle_deg * std::numbers::pi / 180.0;
  const int m = std::max(8, static_cast<int>(std::ceil(2.0 * beta * R / (0.5 * h_c))));
  const double w = 0.15 * R;
  std::map<std::pair<int, int>, int> grid;  // (row, column) -> node number
  int next = n_rubber + 1;
  out << "*NODE, NSET=INDENTER\n";
  for (int j = 0; j <= 2 * m; ++j) {
    const double theta = theta_a - beta + beta * static_cast<double>(j) / m;
    for (int i = 0; i < 3; ++i) {
      if (i == 1 && j % 2 == 1) continue;  // the element centre: not a node of an 8-node quad
      const double r = R - w + 0.5 * w * i;
      const Eigen::Vector2d x = c0 + r * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      grid[{i, j}] = next;
      out << next++ << ", " << x.x() << ", " << x.y() << ", 0\n";
    }
  }

  const int n_tri = static_cast<int>(mesh.triangles.size());
  out << "*ELEMENT, TYPE=CPE6, ELSET=RUBBER\n";
  for (int e = 0; e < n_tri; ++e) {
    out << e + 1;
    for (int k : mesh.triangles[static_cast<size_t>(e)]) out << ", " << k + 1;
    out << "\n";
  }
  out << "*ELEMENT, TYPE=CPE8, ELSET=STEEL\n";
  for (int k = 0; k < m; ++k) {
    const int j = 2 * k;
    // ccw: (inner, j), (outer, j), (outer, j+2), (inner, j+2); mid-sides 12 23 34 41.
    out << n_tri + 1 + k << ", " << grid[{0, j}] << ", " << grid[{2, j}] << ", " << grid[{2, j + 2}] << ", "
        << grid[{0, j + 2}] << ", " << grid[{1, j}] << ", " << grid[{2, j + 1}] << ", " << grid[{1, j + 2}] << ", "
        << grid[{0, j + 1}] << "\n";
  }

  // Slave surface: the free edges, as (element, face) with face k the edge
  // from corner k to corner k+1 (ccx's numbering of 2-D element faces).
  std::map<std::pair<int, int>, std::pair<int, int>> edge_owner;  // sorted corner pair -> (element, face 1..3)
  for (int e = 0; e < n_tri; ++e) {
    const auto& t = mesh.triangles[static_cast<size_t>(e)];
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
      edge_owner[{std::min(a, b), std::max(a, b)}] = {e + 1, k + 1};
    }
  }
  out << "*SURFACE, NAME=RUBBER_FREE, TYPE=ELEMENT\n";
  for (int ei : ind.contact_edges) {
    const auto& nodes = mesh.boundary[static_cast<size_t>(ei)].nodes;
    const auto it = edge_owner.find({std::min(nodes[0], nodes[2]), std::max(nodes[0], nodes[2])});
    if (it == edge_owner.end())
      throw SolverError(setup.name + ": boundary edge " + std::to_string(ei) + " belongs to no triangle");
    out << it->second.first << ", S" << it->second.second << "\n";
  }
  out << "*SURFACE, NAME=INDENTER_ARC, TYPE=ELEMENT\n";
  for (int k = 0; k < m; ++k) out << n_tri + 1 + k << ", S2\n";

  const HyperelasticMaterial& mat = p.material;
  const double D1 = 2.0 / mat.bulk_modulus_Pa;
  out << "*MATERIAL, NAME=RUBBER\n";
  if (mat.c01_Pa == 0.0) {
    out << "*HYPERELASTIC, NEO HOOKE\n" << mat.c10_Pa << ", " << D1 << "\n";
  } else {
    out << "*HYPERELASTIC, MOONEY-RIVLIN\n" << mat.c10_Pa << ", " << mat.c01_Pa << ", " << D1 << "\n";
  }
  out << "*MATERIAL, NAME=STEEL\n*ELASTIC\n2.1e11, 0.3\n";
  out << "*SOLID SECTION, ELSET=RUBBER, MATERIAL=RUBBER\n" << thickness << "\n";
  out << "*SOLID SECTION, ELSET=STEEL, MATERIAL=STEEL\n" << thickness << "\n";

  const bool friction = options.friction && ind.contact.friction > 0.0;
  out << "*SURFACE INTERACTION, NAME=RUBBER_STEEL\n*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n" << penalty << "\n";
  if (friction) {
    const double stick = options.stick_slope_Pa_per_m > 0.0 ? options.stick_slope_Pa_per_m : 0.1 * penalty;
    out << "*FRICTION\n" << ind.contact.friction << ", " << stick << "\n";
  }
  out << "*CONTACT PAIR, INTERACTION=RUBBER_STEEL, TYPE=SURFACE TO SURFACE\nRUBBER_FREE, INDENTER_ARC\n";

  // Supports: every prescribed DOF of the problem (all zero in the stage's setups).
  out << "*BOUNDARY\n";
  for (const auto& [dof, value] : p.prescribed)
    out << dof / 2 + 1 << ", " << dof % 2 + 1 << ", " << dof % 2 + 1 << ", " << value << "\n";

  const int n = options.increments;
  // Increments: ccx diverges near 25 % depth with steps of 1/n (n = 10), so its
  // largest increment is 1/(substeps n), the first 2/5 of that; up to 20
  // cutbacks (I_A) and 50 iterations (I_C) per increment instead of 5 and 16.
  const double dt = 1.0 / (n * options.substeps);
  out << "*STEP, NLGEOM, INC=" << 1000 * n << "\n*CONTROLS, PARAMETERS=TIME INCREMENTATION\n4, 8, 9, 50, 10, 4, 0, 20\n"
      << "*STATIC\n" << 0.4 * dt << ", 1.0, " << 1e-5 * dt << ", " << dt << "\n";
  const Eigen::Vector2d du = ind.end_centre_m - ind.start_centre_m;
  out << "*BOUNDARY\nINDENTER, 1, 1, " << du.x() << "\nINDENTER, 2, 2, " << du.y() << "\n";
  // Every converged increment (not *TIME POINTS: ccx 2.20 then sometimes
  // tries an increment of size 0 right after a time point and stops).
  out << "*NODE PRINT, NSET=INDENTER, TOTALS=ONLY, FREQUENCY=1\nRF\n";
  out << "*END STEP\n";
  return out.str();
}

CalculixIndentationCurve ParseCalculixIndentation(std::string_view dat_text, const IndentationSetup& setup,
                                                  const CalculixRubberOptions& options) {
  const double thickness = CalculixThickness_m(setup, options);
  const double factor = setup.effective_length_m / thickness * (setup.half_model ? 2.0 : 1.0);
  CalculixIndentationCurve curve;
  for (const CalculixTotalForce& f : ParseCalculixTotalForces(dat_text, "INDENTER")) {
    curve.time.push_back(f.time);
    curve.depth_m.push_back(f.time * setup.max_depth_m);
    // RF holds the indenter on its path: the rubber's force on it is -RF.
    Eigen::Vector2d force(-f.force_N.x() * factor, -f.force_N.y() * factor);
    if (setup.half_model) force.x() = 0.0;
    curve.force_N.push_back(force);
  }
  return curve;
}

CalculixIndentationCurve RunCalculixIndentation(const IndentationSetup& setup, const CalculixRubberOptions& options,
                                                const std::string& work_dir) {
  std::string dat;
  try {
    dat = RunCalculix(CalculixIndentationInput(setup, options), work_dir);
  } catch (const SolverError&) {
    // ccx exits non-zero when it gives up; say how far it came.
    std::ifstream partial(std::filesystem::path(work_dir) / "job.dat");
    std::stringstream text;
    text << partial.rdbuf();
    double reached = 0.0;
    try {
      reached = ParseCalculixIndentation(text.str(), setup, options).time.back();
    } catch (const SolverError&) {
    }
    throw SolverError("ccx did not converge beyond step time " + std::to_string(reached) + " (depth " +
                      std::to_string(reached * setup.max_depth_m * 1e3) + " mm) for " + setup.name + "; see " +
                      work_dir + "/ccx.log");
  }
  const CalculixIndentationCurve all = ParseCalculixIndentation(dat, setup, options);
  if (!(all.time.back() > 1.0 - 1e-9))
    throw SolverError("ccx stopped at step time " + std::to_string(all.time.back()) + " for " + setup.name);
  // Resampled at i/n from ccx's own increments (at most 1/(2n) apart).
  CalculixIndentationCurve curve;
  const int n = options.increments;
  curve.force_N = ResampledAtEqualSteps(all.time, all.force_N, n);
  for (int i = 1; i <= n; ++i) {
    curve.time.push_back(static_cast<double>(i) / n);
    curve.depth_m.push_back(curve.time.back() * setup.max_depth_m);
  }
  return curve;
}

}  // namespace simchair
