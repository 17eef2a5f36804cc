// The rubber stage's FE models (stages/rubber_stage.h): the hold-down insert,
// the guide-ring cushion at each approach offset and, with the 3-D insert,
// its 2-D calibration model. An offset +e whose problem is the mirror image
// of -e's (fe/indentation_mirror.h: the generated cushion section) is not
// solved again but written as -e's mirror: for the reference's offsets -20,
// 0, +20 mm, two cushion models instead of three, so the stage's wall time on
// two threads is one cushion and the insert, not two cushions
// (docs/performance-rubber.md).
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/log.h"
#include "fe/indentation.h"
#include "stages/stage_inputs.h"

namespace simchair {

class RubberStageModels {
 public:
  // Builds every setup and model, and so checks them, before anything is
  // solved: InputError (not yet prefixed with the installation file).
  RubberStageModels(const RubberStageInputs& inputs, const Log& log, const std::atomic<bool>* cancel);
  RubberStageModels(const RubberStageModels&) = delete;
  RubberStageModels& operator=(const RubberStageModels&) = delete;

  struct Curves {
    IndentationCurve insert;
    std::vector<IndentationCurve> cushions;   // one per offset, in offsets()'s order
    IndentationCurve insert_2d;               // the 3-D insert's calibration (empty otherwise)
  };
  // Solves the models on `jobs` threads (each model deterministic: the curves
  // do not depend on the threads), their pictures into vtk_dir. With a
  // fe_cache_dir (stages/rubber_fe_cache.h), a solution there for the same
  // inputs but the effective lengths is taken instead, and a new one stored.
  Curves Solve(const Log& log, int jobs, const std::filesystem::path& vtk_dir,
               const std::filesystem::path& fe_cache_dir = {});

  const std::vector<double>& offsets() const { return offsets_; }   // sorted: the cushion table's order
  const IndentationSetup& insert() const { return insert_; }
  const IndentationSetup& insert_2d() const { return insert_2d_; }
  const IndentationSetup& first_cushion() const { return cushions_.front(); }
  bool solid() const { return solid_; }

 private:
  void Add(const IndentationSetup& setup, int dimension, int increments, const Log& log);
  std::vector<IndentationCurve> SolvePerMetre(const Log& log, int jobs, const std::filesystem::path& vtk_dir);

  std::string fe_key_;   // the stage's input hash with both effective lengths set to 0

  std::vector<double> offsets_;
  IndentationSetup insert_, insert_2d_;
  std::vector<IndentationSetup> cushions_;
  bool solid_ = false;
  // The models solved, and per model: its setup, requested increments and
  // the offsets written as its mirror image.
  std::vector<std::unique_ptr<IndentationModel>> models_;
  std::vector<int> dimensions_;
  std::vector<const IndentationSetup*> setups_;
  std::vector<int> increments_;
  std::vector<std::vector<std::string>> mirror_names_;
  // Per offset: the model solved for it or for its mirror image, and whether mirrored.
  std::vector<size_t> cushion_model_;
  std::vector<bool> mirrored_;
};

// For each sorted offset, the smaller offset of which it is the mirror image
// (-e for +e), or -1. Only for the generated section (the annular sector about
// the first contact, symmetric by construction); a user's profile need not be.
std::vector<int> CushionMirrors(const GuideRingCushionInputs& cushion, const std::vector<double>& sorted_offsets);

}  // namespace simchair
