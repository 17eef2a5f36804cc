#include "stages/rubber_stage_models.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "fe/indentation_mirror.h"
#include "stages/rubber_fe_cache.h"
#include "core/vtk_writer.h"
#include "stages/parallel_for.h"
#include "stages/rubber_stage.h"

namespace simchair {

IndentationCurve RunIndentationWritingVtk(const IndentationSetup& setup, IndentationModel& model, int increments,
                                          const Log& log, const std::filesystem::path& vtk_dir) {
  return RunIndentationWritingVtk(setup, model, increments, log, vtk_dir, {});
}

IndentationCurve RunIndentationWritingVtk(const IndentationSetup& setup, IndentationModel& model, int increments,
                                          const Log& log, const std::filesystem::path& vtk_dir,
                                          const std::vector<std::string>& mirror_names) {
  // A picture at the first state past each 1/increments of the depth (every row: 13 MB more).
  std::vector<PvdEntry> pvd;
  std::vector<std::vector<PvdEntry>> mirror_pvd(mirror_names.size());
  double next_m = 0.0;
  const IndentationCurve curve = SolveIndentation(setup, model, increments, log, [&](int, double depth_m,
                                                                                     const IndentationModel& state) {
    if (depth_m < next_m - 1e-9 * setup.max_depth_m) return;
    while (next_m <= depth_m + 1e-9 * setup.max_depth_m) next_m += setup.max_depth_m / increments;
    const VtkUnstructuredGrid grid = setup.R_section_model.isIdentity(0.0)
                                         ? state.DeformedGrid()
                                         : TransformedInPlane(state.DeformedGrid(), setup.R_section_model);
    auto write = [&](const std::string& model_name, const VtkUnstructuredGrid& g, std::vector<PvdEntry>* entries) {
      char name[256];
      std::snprintf(name, sizeof name, "%s_%03zu.vtu", model_name.c_str(), entries->size());
      WriteVtu(vtk_dir / name, g);
      entries->push_back({depth_m, name});
    };
    write(setup.name, grid, &pvd);
    if (!mirror_names.empty()) {
      const VtkUnstructuredGrid mirrored = MirroredAcrossXAxis(grid);
      for (size_t k = 0; k < mirror_names.size(); ++k) write(mirror_names[k], mirrored, &mirror_pvd[k]);
    }
  });
  WritePvd(vtk_dir / (setup.name + ".pvd"), pvd);
  for (size_t k = 0; k < mirror_names.size(); ++k) WritePvd(vtk_dir / (mirror_names[k] + ".pvd"), mirror_pvd[k]);
  return curve;
}

std::vector<int> CushionMirrors(const GuideRingCushionInputs& gr, const std::vector<double>& offsets) {
  std::vector<int> mirror_of(offsets.size(), -1);
  if (!gr.model.profile_m.empty()) return mirror_of;
  const double scale = TubeOuterRadius_m(gr.steel.ring_section) + gr.cushion_thickness_m;
  for (size_t i = 0; i < offsets.size(); ++i) {
    if (offsets[i] <= 0.0) continue;
    for (size_t j = 0; j < i; ++j)
      if (mirror_of[j] < 0 && std::abs(offsets[i] + offsets[j]) <= 1e-12 * scale) {
        mirror_of[i] = static_cast<int>(j);
        break;
      }
  }
  return mirror_of;
}

RubberStageModels::RubberStageModels(const RubberStageInputs& inst, const Log& log, const std::atomic<bool>* cancel)
    : offsets_(inst.guide_ring.approach_offsets_m),
      solid_(inst.hold_down_ring.model.dimension == kSolidIndentationDimension) {
  insert_ = HoldDownInsertSetup(inst.hold_down_ring);
  insert_.stepping.cancel = cancel;
  insert_2d_ = insert_, insert_2d_.name += "_2d";
  std::sort(offsets_.begin(), offsets_.end());
  const std::vector<int> mirror_of = CushionMirrors(inst.guide_ring, offsets_);
  for (size_t i = 0; i < offsets_.size(); ++i) {
    // Offset 0 of the generated section is its own mirror image: its half.
    const bool half = offsets_[i] == 0.0 && inst.guide_ring.model.profile_m.empty();
    cushions_.push_back(GuideRingCushionSetup(inst.guide_ring, offsets_[i], half));
    cushions_.back().name = "guide_ring_cushion_offset_" + std::to_string(i);
    cushions_.back().stepping.cancel = cancel;
  }
  Add(insert_, inst.hold_down_ring.model.dimension, inst.hold_down_ring.model.depth_increments, log);
  cushion_model_.resize(offsets_.size());
  mirrored_.assign(offsets_.size(), false);
  for (size_t i = 0; i < offsets_.size(); ++i) {
    if (mirror_of[i] >= 0) continue;
    cushion_model_[i] = models_.size();
    Add(cushions_[i], inst.guide_ring.model.dimension, inst.guide_ring.model.depth_increments, log);
  }
  for (size_t i = 0; i < offsets_.size(); ++i) {
    if (mirror_of[i] < 0) continue;
    cushion_model_[i] = cushion_model_[static_cast<size_t>(mirror_of[i])];
    mirrored_[i] = true;
    mirror_names_[cushion_model_[i]].push_back(cushions_[i].name);
  }
  if (solid_) Add(insert_2d_, kPlanarIndentationDimension, inst.hold_down_ring.model.depth_increments, log);
  RubberStageInputs fe = inst;
  fe.hold_down_ring.contact_length_m = 0.0;
  fe.guide_ring.cushion_contact_length_m = 0.0;
  fe_key_ = RubberStageInputHash(fe);
}

void RubberStageModels::Add(const IndentationSetup& setup, int dimension, int increments, const Log& log) {
  models_.push_back(MakeIndentationModel(setup, dimension, log));
  dimensions_.push_back(dimension);
  setups_.push_back(&setup);
  increments_.push_back(increments);
  mirror_names_.emplace_back();
}

std::vector<IndentationCurve> RubberStageModels::SolvePerMetre(const Log& log, int jobs,
                                                               const std::filesystem::path& vtk_dir) {
  std::vector<IndentationCurve> curves(models_.size());
  ParallelFor(models_.size(), jobs, [&](std::size_t i) {
    std::string what = setups_[i]->name + ", " + std::to_string(setups_[i]->problem.mesh.triangles.size()) + " elements";
    for (const std::string& m : mirror_names_[i]) what += "; " + m + " its mirror image";
    log.Info("rubber: " + what);
    IndentationSetup per_metre = *setups_[i];
    per_metre.effective_length_m = 1.0;
    curves[i] = RunIndentationWritingVtk(per_metre, *models_[i], increments_[i], log, vtk_dir, mirror_names_[i]);
  });
  return curves;
}

RubberStageModels::Curves RubberStageModels::Solve(const Log& log, int jobs, const std::filesystem::path& vtk_dir,
                                                   const std::filesystem::path& fe_cache_dir) {
  std::vector<std::string> names;
  for (const IndentationSetup* s : setups_) names.push_back(s->name);
  std::vector<IndentationCurve> curves;
  std::optional<RubberFeSolution> cached;
  if (!fe_cache_dir.empty()) cached = LoadRubberFeSolution(fe_cache_dir, fe_key_, vtk_dir);
  if (cached && cached->model_names == names) {
    log.Info("rubber: the FE solution of these inputs (all but the effective lengths) from " +
             (fe_cache_dir / fe_key_).string());
    curves = cached->curves;
  } else {
    curves = SolvePerMetre(log, jobs, vtk_dir);
    if (!fe_cache_dir.empty()) {
      std::filesystem::create_directories(fe_cache_dir);
      StoreRubberFeSolution(fe_cache_dir, fe_key_, {names, curves}, vtk_dir);
    }
  }
  // The planar models' force per metre times the setup's effective length
  // (exactly the product the curve recorder formed before: its other factor,
  // 2 for a half model, is a power of two); the 3-D segment's is the head's.
  for (size_t i = 0; i < curves.size(); ++i)
    if (dimensions_[i] == kPlanarIndentationDimension)
      for (Eigen::Vector3d& f : curves[i].force_N) f *= setups_[i]->effective_length_m;
  Curves c;
  c.insert = curves.front();
  for (size_t i = 0; i < offsets_.size(); ++i) {
    const IndentationCurve& own = curves[cushion_model_[i]];
    c.cushions.push_back(mirrored_[i] ? MirroredAcrossXAxis(own) : own);
  }
  if (solid_) c.insert_2d = curves.back();
  return c;
}

}  // namespace simchair
