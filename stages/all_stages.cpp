#include "stages/all_stages.h"

#include "stages/combine_stage.h"
#include "stages/fatigue_stage.h"
#include "stages/fit_liner_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/simulate_stage.h"

namespace simchair {

const std::vector<const StageDescriptor*>& AllStages() {
  static const std::vector<const StageDescriptor*> stages = {&RingStage(),    &RubberStage(),   &FitLinerStage(),
                                                             &CombineStage(), &SimulateStage(), &FatigueStage()};
  return stages;
}

std::vector<std::string> InputFileKeys() {
  std::vector<std::string> keys;
  for (const StageDescriptor* stage : AllStages())
    for (const InputFileKey& file : stage->files) keys.push_back(file.key);
  return keys;
}

}  // namespace simchair
