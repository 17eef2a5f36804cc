// The `simchair rubber` stage: the spring characteristics of the hold-down
// ring's rubber insert (paper Figs. 7-9) and of the guide ring's rubber cushion
// (Figs. 10, 13, 14) from 2-D large-strain hyperelastic contact models
// (planar_rubber_contact_model.h). Writes hold_down_insert.csv (force and contact
// width vs depth) and guide_ring_cushion.csv (F_h, F_v, F_res and alpha vs
// depth, a grid over the arm's approach offsets), a .vtu per increment with a
// .pvd per curve (the pictures of Figs. 8 and 14) and an SVG per curve.
//
// 2-D idealisations (docs/rubber-model.md):
//  - insert: plane strain of the insert's cross-section (half, by symmetry),
//    bonded on the steel base, the hanger head a rigid circle, force per metre
//    times hold_down_ring.contact_length;
//  - cushion: plane strain of the ring tube's cross-section (x radial outward,
//    y up), the sleeve bonded to the rigid tube, the arm a rigid circle of
//    arm_radius moving horizontally towards the wheel axis at a height offset
//    from the tube centre; force per metre times the effective length
//    guide_ring.cushion.contact_length (default one arm diameter along the
//    ring, the crossing width of arm and tube).
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include "core/gnuplot.h"
#include "core/installation.h"
#include "core/spring_table.h"
#include "core/log.h"
#include "fe/indentation.h"
#include "stages/stage_descriptor.h"
#include "stages/stage_inputs.h"

namespace simchair {

// The tube outer radius from "CHS 114.3x5" (mm) -> 0.05715 m. InputError otherwise.
double TubeOuterRadius_m(const std::string& ring_section);

// The parameters valid (core/parameter_checks.h: the installation reader and
// any other front end check them; here only what needs the mesh or the tube).
IndentationSetup HoldDownInsertSetup(const HoldDownInsertInputs& p);
IndentationSetup HoldDownInsertSetup(const HoldDownRingParameters& p);  // of HoldDownInsertInputs::From(p)
// The cushion model for the approach at `offset_m` above the tube centre.
IndentationSetup GuideRingCushionSetup(const GuideRingCushionInputs& p, double offset_m);
IndentationSetup GuideRingCushionSetup(const GuideRingParameters& p, double offset_m);
// Offset 0 of the generated section as its symmetric half (the stage's model
// there: half the elements), turned so that its symmetry line is x = 0; its
// curve is the whole cushion's, in the section's axes.
IndentationSetup GuideRingCushionSetup(const GuideRingCushionInputs& p, double offset_m, bool symmetric_half);

// RunIndentation (fe/indentation.h) writing <name>_NNN.vtu of each converged
// state into vtk_dir and, when the run is complete, <name>.pvd.
IndentationCurve RunIndentationWritingVtk(const IndentationSetup& setup, IndentationModel& model, int increments,
                                          const Log& log, const std::filesystem::path& vtk_dir);
// The same, also writing the mirror image (fe/indentation_mirror.h) of each
// state as <mirror_name>_NNN.vtu and its .pvd, for every name given.
IndentationCurve RunIndentationWritingVtk(const IndentationSetup& setup, IndentationModel& model, int increments,
                                          const Log& log, const std::filesystem::path& vtk_dir,
                                          const std::vector<std::string>& mirror_names);

// With [hold_down_ring.model] dimension = 3 (issue 30): the 2-D curve of
// `planar` beside the 3-D one and L_eff = F_3D / (F_2D per metre) per depth,
// hold_down_insert_2d.csv (rubber_stage_calibration.cpp).
struct TableContract;
const TableContract& HoldDownInsertCalibrationContract();
SvgPlot WriteInsertCalibration(const std::filesystem::path& out_dir, const std::string& hash,
                               const IndentationSetup& planar, const IndentationCurve& curve_2d,
                               const IndentationCurve& curve_3d);
// Its picture, hold_down_insert_calibration.svg (the report shows it): F_3D,
// the 2-D curve x contact_length and L_eff over the depth.
SvgPlot InsertCalibrationPlot(const SpringTable& calibration, double contact_length_m,
                              const std::filesystem::path& out_dir);

// Reads the insert's and the cushion's keys and their rubbers; writes
// hold_down_insert.csv and guide_ring_cushion.csv.
const StageDescriptor& RubberStage();
std::string RubberStageInputHash(const RubberStageInputs& inputs);
std::string RubberStageInputHash(const Installation& inst);  // of RubberStageInputs::From(inst)
// The whole stage, on its inputs value alone; the insert and the cushion
// offsets run on `jobs` threads (0: all cores), with results independent of
// the number of threads.
void RunRubberStage(const RubberStageInputs& inputs, const std::filesystem::path& out_dir, const Log& log,
                    int jobs = 0);
void RunRubberStage(const Installation& inst, const std::filesystem::path& out_dir, const Log& log, int jobs = 0);
// The same, stopped by `cancel` (Ctrl-C from Python, issue 31): set by another
// thread, every model stops before its next increment with Cancelled
// (core/error.h) and nothing is written.
void RunRubberStage(const RubberStageInputs& inputs, const std::filesystem::path& out_dir, const Log& log, int jobs,
                    const std::atomic<bool>* cancel);
// ... and with a store of FE solutions shared between runs (a sweep's or a
// study's, stages/rubber_fe_cache.h): a run whose inputs differ from a stored
// one's only in the effective lengths is not solved again.
void RunRubberStage(const RubberStageInputs& inputs, const std::filesystem::path& out_dir, const Log& log, int jobs,
                    const std::atomic<bool>* cancel, const std::filesystem::path& fe_cache_dir);

}  // namespace simchair
