#include "stages/rubber_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/gnuplot.h"
#include "core/spring_table.h"
#include "core/vtk_writer.h"
#include "meshes/beam_section.h"
#include "stages/rubber_stage_models.h"
#include "stages/stage_tasks.h"
#include "stages/table_contract.h"

namespace simchair {
namespace {

// Normal penalty 1000 mu / h_c (as the CalculiX peer's): an increment's
// penalty solution penetrates dp h_c / (1000 mu), so the Uzawa updates are
// few. At 30 mu / h_c (before issue 26) the confined rubber under the head was
// far stiffer than the penalty, the updates failed and the accepted states had
// the rubber 0.9 mm inside the head at 65 % depth. Stick penalty a tenth (as
// ccx's): a stiffer one made Newton cycle between stick and slip.
ContactParameters ContactFor(const HyperelasticMaterial& m, double contact_size, double friction) {
  ContactParameters c;
  c.normal_penalty_Pa_per_m = 1000.0 * m.ShearModulus_Pa() / contact_size;
  c.tangential_penalty_Pa_per_m = 0.1 * c.normal_penalty_Pa_per_m;
  c.friction = friction;
  c.smoothing_Pa = 1e-4 * m.ShearModulus_Pa();
  return c;
}

// The rigid circle (hanger head or arm) of radius r from `start` (clear of the
// rubber) along setup->approach to the setup's depth, with the contact
// controls of ContactFor and the augmented-Lagrangian stop at 0.2 % of the
// contact element size; the mesh's edge kinds give supports and contact edges.
void AddCircularIndenter(double radius_m, const Eigen::Vector2d& start_m, double friction, double contact_size_m,
                         double thickness_m, IndentationSetup* setup) {
  RubberContactProblem& p = setup->problem;
  IndenterLoading ind;
  ind.indenter.shape = RigidIndenter::Shape::kCircle;
  ind.indenter.radius_m = radius_m;
  ind.start_centre_m = start_m;
  ind.end_centre_m = start_m + setup->max_depth_m * setup->approach;
  ind.contact = ContactFor(p.material, contact_size_m, friction);
  ind.penetration_tolerance_m = 2e-3 * contact_size_m;
  ind.max_augmentations = 4;
  ApplyProfileEdgeKinds(&p, &ind);
  p.indenter = ind;
  // Automatic load stepping, the rows fine enough for linear interpolation
  // within 1 % from 2 % of the thickness up (fe/indentation.h).
  setup->rubber_thickness_m = thickness_m;
  setup->stepping.adaptive = true;
  setup->stepping.first_row_depth_m = 0.02 * thickness_m;
}

// The section swept about the wheel's axis (issue 30: "the insert's
// cross-section swept along the ring's arc"). In the wheel's (r, z)
// half-plane the section's y is the insert's normal (-cos a, -sin a) (towards
// the axis and down, a = normal_rad) and its x = (sin a, -cos a); the radial
// direction e_r is then m = (sin a, -cos a) in section axes, the wheel's axis
// the line along d = (-cos a, -sin a) at R = radius_m from the contact point
// on the side of -m (meshes/segment_wedge_mesh.h). That axis is oblique to
// the section's symmetry line, so the sweep is of the whole section; the steel
// beside the insert follows as a cone (fe/segment_problem.cpp). Which way x
// points is a choice: the mirror image gives the same force along the normal.
IndentationSetup SweptAlongTheRingsArc(const IndentationSetup& half_or_whole, double radius_m, double normal_rad,
                                       const Eigen::Vector2d& contact_point_m) {
  IndentationSetup s = half_or_whole.half_model ? OnWholeSection(half_or_whole) : half_or_whole;
  s.name = half_or_whole.name;
  const Eigen::Vector2d m(std::sin(normal_rad), -std::cos(normal_rad));
  s.segment.sweep.radius_m = radius_m;
  s.segment.sweep.axis_direction = Eigen::Vector2d(m.y(), -m.x());
  s.segment.sweep.reference_point_m = contact_point_m;
  return s;
}

std::string Format(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

double TubeOuterRadius_m(const std::string& ring_section) {
  return CircularTubeDimensionsOf(ring_section, "guide_ring.steel.ring_section (the rubber cushion model)")
      .outer_radius_m;
}

IndentationSetup HoldDownInsertSetup(const HoldDownInsertInputs& hd) {
  const std::string key = "hold_down_ring";
  IndentationSetup s;
  s.name = "hold_down_insert";
  s.effective_length_m = hd.contact_length_m;
  const double t = hd.insert_thickness_m;
  s.max_depth_m = hd.model.max_depth_fraction * t;
  RubberContactProblem& p = s.problem;
  p.material = HyperelasticMaterialFrom(hd.rubber, "rubbers." + hd.rubber.name);
  p.kinematics = PlanarKinematics::kPlaneStrain;
  RubberProfile profile;
  double centre_x = 0.0, top = t, base_y = 0.0;
  if (hd.model.profile_m.empty()) {
    profile = RectangularInsertHalfProfile(0.5 * hd.insert_width_m, t);
    s.half_model = true;
  } else {
    double ymin = 1e300, xmin = 1e300, xmax = -1e300, ymax = -1e300;
    for (const auto& v : hd.model.profile_m) ymin = std::min(ymin, v.y()), ymax = std::max(ymax, v.y()),
                                             xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
    auto on_base = [](const Eigen::Vector2d& x, const void* c) {
      return std::abs(x.y() - *static_cast<const double*>(c)) <= 1e-9;
    };
    profile = UserProfile(hd.model.profile_m, key + ".model.profile", on_base, &ymin);
    centre_x = 0.5 * (xmin + xmax);
    top = ymax;
    base_y = ymin;
    s.max_depth_m = hd.model.max_depth_fraction * (ymax - ymin);
  }
  // Fine zone: the contact half-width at the final depth, with margin.
  const double a_max = std::sqrt(2.0 * hd.head_radius_m * s.max_depth_m);
  MeshSizing sizing;
  sizing.element_size_m = hd.model.element_size_m;
  sizing.contact_element_size_m = std::min(hd.model.contact_element_size_m, hd.model.element_size_m);
  sizing.contact_centre_m = Eigen::Vector2d(centre_x, top);
  sizing.contact_radius_m = 1.3 * a_max + sizing.contact_element_size_m;
  p.mesh = MeshRubberSection(profile, sizing);
  // The 3-D segment (dimension 3): half the arc, layers as the section's
  // elements; straight, or along the ring's arc below.
  s.segment.sweep = {0.0, 0.5 * hd.segment_arc_m, sizing.element_size_m, sizing.contact_element_size_m,
                     sizing.contact_radius_m + 0.5 * hd.head_length_m, sizing.grading};
  s.segment.head_length_m = hd.head_length_m;
  AddCircularIndenter(hd.head_radius_m, Eigen::Vector2d(centre_x, top + hd.head_radius_m), hd.friction,
                      sizing.contact_element_size_m, top - base_y, &s);
  // The steel the insert is bonded on goes on beside it (the ring's RHS and
  // angle section, paper Fig. 7): the rubber bulging out at the sides rests on
  // that plane instead of passing through it (at 50 % depth it would, and the
  // elements at the bonded corner fold).
  RigidObstacle base;
  base.shape.shape = RigidIndenter::Shape::kFlat;
  base.shape.face_normal = Eigen::Vector2d(0.0, 1.0);
  base.centre_m = Eigen::Vector2d(centre_x, base_y);
  p.indenter->obstacles.push_back(base);
  if (hd.arc_radius_m > 0.0) s = SweptAlongTheRingsArc(s, hd.arc_radius_m, hd.arc_normal_rad, Eigen::Vector2d(centre_x, top));
  return s;
}

IndentationSetup GuideRingCushionSetup(const GuideRingCushionInputs& gr, double offset_m) {
  return GuideRingCushionSetup(gr, offset_m, false);
}

IndentationSetup GuideRingCushionSetup(const GuideRingCushionInputs& gr, double offset_m, bool symmetric_half) {
  const std::string key = "guide_ring";
  const double ri = TubeOuterRadius_m(gr.steel.ring_section);
  const double ro = ri + gr.cushion_thickness_m;
  if (!(std::abs(offset_m) < 0.9 * ro))
    throw InputError(key + ".cushion.approach_offsets: offset " + Format(offset_m) +
                     " m misses the cushion (expected |offset| < 0.9 x its outer radius " + Format(ro) + " m)");
  if (symmetric_half && (offset_m != 0.0 || !gr.model.profile_m.empty()))
    throw std::logic_error("GuideRingCushionSetup: a symmetric half only of the generated section at offset 0");
  IndentationSetup s;
  s.name = "guide_ring_cushion";
  s.effective_length_m = gr.cushion_contact_length_m;  // guide_ring.cushion.contact_length
  // The symmetric half (offset 0 of the generated section, symmetric about the
  // tube's horizontal axis): its upper half turned by -90 deg, so that the
  // symmetry line is x = 0 as the half models' (fe/indentation.h; forces and
  // pictures turned back by R_section_model). Half the elements, the same
  // problem: IndentationMirror.CushionSymmetricHalf... (tests/stages/rubber_stage_mirror_test.cpp).
  const Eigen::Matrix2d R_model_section =
      symmetric_half ? (Eigen::Matrix2d() << 0.0, 1.0, -1.0, 0.0).finished() : Eigen::Matrix2d::Identity();
  s.R_section_model = R_model_section.transpose();
  s.half_model = symmetric_half;
  s.approach = R_model_section * Eigen::Vector2d(-1.0, 0.0);
  RubberContactProblem& p = s.problem;
  p.material = HyperelasticMaterialFrom(gr.rubber, "rubbers." + gr.rubber.name);
  p.kinematics = PlanarKinematics::kPlaneStrain;
  const double rc = ro + gr.arm_radius_m;
  const Eigen::Vector2d start = R_model_section * Eigen::Vector2d(std::sqrt(rc * rc - offset_m * offset_m), offset_m);
  const Eigen::Vector2d first_contact = ro * start.normalized();
  s.max_depth_m = gr.model.max_depth_fraction * gr.cushion_thickness_m;
  const double r_eff = ro * gr.arm_radius_m / (ro + gr.arm_radius_m);
  const double a_max = std::sqrt(2.0 * r_eff * s.max_depth_m);
  MeshSizing sizing;
  sizing.element_size_m = gr.model.element_size_m;
  sizing.contact_element_size_m = std::min(gr.model.contact_element_size_m, gr.model.element_size_m);
  sizing.contact_centre_m = first_contact;
  sizing.contact_radius_m = 1.5 * a_max + sizing.contact_element_size_m;
  RubberProfile profile;
  if (gr.model.profile_m.empty()) {
    // The half annulus facing the arm (+-100 deg about the first contact
    // direction); the far side carries nothing, being bonded to the tube.
    const double theta0 = std::atan2(first_contact.y(), first_contact.x());
    const double half = 100.0 * std::numbers::pi / 180.0;
    const auto size_at = [&sizing](const Eigen::Vector2d& x) { return sizing.SizeAt(x); };
    if (symmetric_half) {
      profile = AnnularSectorProfile(ri, gr.cushion_thickness_m, theta0, theta0 + half, size_at);
      profile.edge_kinds.back() = ProfileEdgeKind::kSymmetry;  // the cut end on x = 0 (the symmetry line)
    } else {
      profile = AnnularSectorProfile(ri, gr.cushion_thickness_m, theta0 - half, theta0 + half, size_at);
    }
  } else {
    auto on_tube = [](const Eigen::Vector2d& x, const void* c) {
      return std::abs(x.norm() - *static_cast<const double*>(c)) <= 1e-6 * *static_cast<const double*>(c);
    };
    profile = UserProfile(gr.model.profile_m, key + ".cushion.model.profile", on_tube, &ri);
  }
  p.mesh = MeshRubberSection(profile, sizing);
  AddCircularIndenter(gr.arm_radius_m, start, gr.friction, sizing.contact_element_size_m, gr.cushion_thickness_m, &s);
  return s;
}

const StageDescriptor& RubberStage() {
  // The insert's and the cushion's own geometry, friction, rubber and FE
  // controls; not where the rings sit on the wheel (that acts in combine and
  // simulate), the tube's size from the steel ring's section alone.
  static const StageDescriptor stage = WithTasks(WithInputs<RubberStageInputs>({
      "rubber",
      "rubber-2d-4",  // 2: issue 26 (penalty, base plane, adaptive rows); 3: +e cushion offsets as mirrors of -e;
                      // 4: chord steps, the closed-form dP/dF, unscaled KLU (rows placed anew)
      {"hold_down_ring.head_radius", "hold_down_ring.head_length", "hold_down_ring.insert_thickness",
       "hold_down_ring.insert_width", "hold_down_ring.contact_length", "hold_down_ring.friction", "hold_down_ring.rubber", "hold_down_ring.model",
       "rubbers.{hold_down_ring.rubber}", "guide_ring.arm_radius", "guide_ring.friction", "guide_ring.rubber",
       "guide_ring.cushion", "guide_ring.steel.ring_section", "rubbers.{guide_ring.rubber}"},
      {},
      {},
      {&HoldDownInsertContract(), &GuideRingCushionContract()},
      // The FE is elastic: the rubbers' loss factor acts in simulate.
      {"rubbers.{hold_down_ring.rubber}.loss_factor", "rubbers.{guide_ring.rubber}.loss_factor"}}), &RubberStageTasks);
  return stage;
}

std::string RubberStageInputHash(const RubberStageInputs& inputs) {
  return InputHashOf(RubberStage(), {}, CanonicalText(inputs), {});
}

namespace {

// The two tables from the solved curves (columns: stages/table_contract.h).
struct RubberTables {
  SpringTable hold_down_insert, guide_ring_cushion;
};

RubberTables RubberStageTables(const RubberStageInputs& inst, const std::string& hash, const IndentationSetup& insert,
                               const IndentationSetup& cushion, const std::vector<double>& offsets,
                               const IndentationCurve& insert_curve,
                               const std::vector<IndentationCurve>& cushion_curves) {
  RubberTables t;
  SpringTable& hd = t.hold_down_insert;
  SpringTable& gc = t.guide_ring_cushion;
  const Eigen::Index insert_rows = static_cast<Eigen::Index>(insert_curve.depth_m.size());
  Eigen::VectorXd depth(insert_rows), force(insert_rows), width(insert_rows);
  for (Eigen::Index i = 0; i < insert_rows; ++i) {
    depth(i) = insert_curve.depth_m[i];
    force(i) = -insert_curve.force_N[i].head<2>().dot(insert.approach) + 0.0;  // + 0: no "-0" in the undeformed row
    width(i) = insert_curve.contact_width_m[i];
  }
  hd = HoldDownInsertContract().TableOf({{"depth_m", depth}, {"force_N", force}, {"contact_width_m", width}});
  hd.metadata = NewTableMetadata("simchair rubber", hash);
  hd.metadata.entries = {
      {"model", inst.hold_down_ring.model.dimension == kSolidIndentationDimension
                    ? "3-D segment of the insert (a quarter by its two symmetry planes), 15-node mean-dilatation "
                      "wedges, rigid sphere or capsule head (head_length); force = the whole head's"
                    : "plane strain 2-D section of the insert (half, symmetric), 6-node mean-dilatation triangles, "
                      "rigid circular hanger head; force = per-metre force x contact_length"},
      {"contact_length_m", Format(inst.hold_down_ring.contact_length_m)},
      {"friction", Format(inst.hold_down_ring.friction)},
      {"elements", std::to_string(insert_curve.elements)},
  };
  const Eigen::Index rows_per = static_cast<Eigen::Index>(cushion_curves.front().depth_m.size());
  const Eigen::Index rows = rows_per * static_cast<Eigen::Index>(offsets.size());
  Eigen::VectorXd offset(rows), c_depth(rows), f_h(rows), f_v(rows), f_res(rows), alpha(rows), c_width(rows);
  for (size_t o = 0; o < offsets.size(); ++o) {
    const auto& c = cushion_curves[o];
    for (Eigen::Index i = 0; i < rows_per; ++i) {
      const Eigen::Index r = static_cast<Eigen::Index>(o) * rows_per + i;
      const Eigen::Vector2d f = c.force_N[i].head<2>();  // the planar section's
      offset(r) = offsets[o], c_depth(r) = c.depth_m[i], f_h(r) = f.x(), f_v(r) = f.y(), f_res(r) = f.norm();
      alpha(r) = f.norm() > 0.0 ? std::atan2(f.x(), f.y()) * 180.0 / std::numbers::pi : 90.0;
      c_width(r) = c.contact_width_m[i];
    }
  }
  gc = GuideRingCushionContract().TableOf({{"offset_m", offset}, {"depth_m", c_depth}, {"F_h_N", f_h}, {"F_v_N", f_v},
                                           {"F_res_N", f_res}, {"alpha_deg", alpha}, {"contact_width_m", c_width}});
  gc.metadata = NewTableMetadata("simchair rubber", hash);
  gc.metadata.entries = {
      {"model", "plane strain 2-D section of the ring tube with its cushion bonded on the rigid tube, rigid "
                "circular arm approaching horizontally towards the wheel axis; force = per-metre force x "
                "effective length (arm diameter)"},
      {"effective_length_m", Format(cushion.effective_length_m)},
      {"tube_outer_radius_m", Format(TubeOuterRadius_m(inst.guide_ring.steel.ring_section))},
      {"alpha", "angle between F_res and the vertical, atan2(F_h, F_v)"},
      {"friction", Format(inst.guide_ring.friction)},
  };
  for (const auto* table : {&hd, &gc})
    for (Eigen::Index i = 0; i < table->values.size(); ++i)
      if (!std::isfinite(table->values.data()[i])) throw SolverError("rubber: a result is not finite");
  HoldDownInsertContract().CheckWritten(hd);
  GuideRingCushionContract().CheckWritten(gc);
  return t;
}

// The two pictures: the insert's force and contact width, the cushion's
// forces and direction per approach offset (paper Fig. 13).
std::vector<SvgPlot> RubberStagePlots(const RubberTables& t, const std::vector<double>& offsets,
                                      const std::filesystem::path& out_dir) {
  const SpringTable& hd = t.hold_down_insert;
  const SpringTable& gc = t.guide_ring_cushion;
  const Eigen::Index rows_per = gc.values.rows() / static_cast<Eigen::Index>(offsets.size());
  std::ostringstream p1;
  p1 << "set title 'hold-down ring insert (2-D plane strain x contact length)'\nset xlabel 'depth [mm]'\n"
        "set ylabel 'force [N]'\nset y2label 'contact width [mm]'\nset ytics nomirror\nset y2tics\nset grid\n"
        "set key top left\n";
  std::vector<std::vector<double>> insert_rows;
  for (Eigen::Index i = 0; i < hd.values.rows(); ++i)
    insert_rows.push_back({hd.values(i, 0) * 1e3, hd.values(i, 1), hd.values(i, 2) * 1e3});
  p1 << GnuplotDataBlock("d", insert_rows) << "plot $d using 1:2 with linespoints title 'force', $d using 1:3 axes x1y2 with lines dt 2 title "
        "'contact width'\n";

  std::ostringstream p2;
  p2 << "set title 'guide-ring cushion (paper Fig. 13)'\nset xlabel 'depth [mm]'\nset ylabel 'force [N]'\n"
        "set y2label 'alpha [deg]'\nset ytics nomirror\nset y2tics\nset grid\nset key top left\n";
  for (size_t o = 0; o < offsets.size(); ++o) {
    std::vector<std::vector<double>> offset_rows;
    for (Eigen::Index i = 0; i < rows_per; ++i) {
      const auto r = gc.values.row(static_cast<Eigen::Index>(o) * rows_per + i);
      offset_rows.push_back({r(1) * 1e3, r(2), r(3), r(4), r(5)});
    }
    p2 << GnuplotDataBlock(std::string("o").append(std::to_string(o)), offset_rows);  // not "o" + ...: GCC 12 -O3 warns wrongly (PR 105651)
  }
  p2 << "plot ";
  for (size_t o = 0; o < offsets.size(); ++o) {
    const std::string t = "offset " + Format(offsets[o] * 1e3) + " mm";
    p2 << (o ? ", " : "") << "$o" << o << " using 1:4 with lines lw 2 lc " << o + 1 << " title 'F_{res} " << t
       << "', $o" << o << " using 1:2 with lines dt 2 lc " << o + 1 << " title 'F_h', $o" << o
       << " using 1:3 with lines dt 3 lc " << o + 1 << " title 'F_v', $o" << o << " using 1:5 axes x1y2 with lines dt 4 lc "
       << o + 1 << " title 'alpha'";
  }
  p2 << "\n";
  return {{out_dir / "hold_down_insert.svg", p1.str()}, {out_dir / "guide_ring_cushion.svg", p2.str(), "900,600"}};
}

}  // namespace

void RunRubberStage(const RubberStageInputs& inst, const std::filesystem::path& out_dir, const Log& log, int jobs) {
  RunRubberStage(inst, out_dir, log, jobs, nullptr);
}

void RunRubberStage(const RubberStageInputs& inst, const std::filesystem::path& out_dir, const Log& log, int jobs,
                    const std::atomic<bool>* cancel) {
  RunRubberStage(inst, out_dir, log, jobs, cancel, {});
}

void RunRubberStage(const RubberStageInputs& inst, const std::filesystem::path& out_dir, const Log& log, int jobs,
                    const std::atomic<bool>* cancel, const std::filesystem::path& fe_cache_dir) {
  const std::string hash = RubberStageInputHash(inst);
  // Every setup and model built, and so checked, before any is solved or
  // anything is written: input errors first, named with the installation file.
  std::unique_ptr<RubberStageModels> models;
  try {
    models = std::make_unique<RubberStageModels>(inst, log, cancel);
  } catch (const InputError& e) {
    if (inst.source.empty()) throw;
    throw InputError(inst.source.string() + ": " + e.what());
  }
  // Solve everything into memory, VTK into a scratch directory renamed at the
  // end, so that a SolverError leaves no partial output.
  const std::filesystem::path vtk_tmp = out_dir / ".rubber_vtk.tmp";
  std::filesystem::remove_all(vtk_tmp);
  std::filesystem::create_directories(vtk_tmp);
  RubberStageModels::Curves curves;
  try {
    curves = models->Solve(log, jobs, vtk_tmp, fe_cache_dir);
  } catch (...) {
    std::filesystem::remove_all(vtk_tmp);
    throw;
  }
  // The cushion table is a grid (one block per offset, the same depths).
  const std::vector<double>& offsets = models->offsets();
  const RubberTables tables = RubberStageTables(inst, hash, models->insert(), models->first_cushion(), offsets,
                                                curves.insert, OnCommonRows(curves.cushions));
  std::filesystem::create_directories(out_dir);
  for (const auto& entry : std::filesystem::directory_iterator(vtk_tmp)) {
    const auto target = out_dir / entry.path().filename();
    std::filesystem::rename(entry.path(), target);
  }
  std::filesystem::remove_all(vtk_tmp);
  WriteSpringTable(out_dir / HoldDownInsertContract().file, tables.hold_down_insert);
  WriteSpringTable(out_dir / GuideRingCushionContract().file, tables.guide_ring_cushion);
  std::vector<SvgPlot> plots = RubberStagePlots(tables, offsets, out_dir);
  if (models->solid())
    plots.push_back(WriteInsertCalibration(out_dir, hash, models->insert_2d(), curves.insert_2d, curves.insert));
  RenderSvgPlots(plots, log);
}

}  // namespace simchair
