// The rubber stage's entry points that take the installation (or one of its
// parameter sections), as the commands and the tests call them: each cuts
// the stage's inputs value (stages/stage_inputs.h) and runs on that alone.
#include "stages/rubber_stage.h"

namespace simchair {

IndentationSetup HoldDownInsertSetup(const HoldDownRingParameters& p) {
  return HoldDownInsertSetup(HoldDownInsertInputs::From(p));
}

IndentationSetup GuideRingCushionSetup(const GuideRingParameters& p, double offset_m) {
  return GuideRingCushionSetup(GuideRingCushionInputs::From(p), offset_m);
}

std::string RubberStageInputHash(const Installation& inst) { return RubberStageInputHash(RubberStageInputs::From(inst)); }

void RunRubberStage(const Installation& inst, const std::filesystem::path& out_dir, const Log& log, int jobs) {
  RunRubberStage(RubberStageInputs::From(inst), out_dir, log, jobs);
}

}  // namespace simchair
