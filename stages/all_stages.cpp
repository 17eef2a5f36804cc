#include "stages/all_stages.h"

#include <algorithm>

#include "stages/combine_stage.h"
#include "stages/fatigue_stage.h"
#include "stages/fit_liner_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/simulate_stage.h"
#include "stages/table_contract.h"

namespace simchair {

const std::vector<const StageDescriptor*>& AllStages() {
  static const std::vector<const StageDescriptor*> stages = {&RingStage(),    &RubberStage(),   &FitLinerStage(),
                                                             &CombineStage(), &SimulateStage(), &FatigueStage()};
  return stages;
}

std::vector<const StageDescriptor*> StagesReadFrom(const StageDescriptor& stage) {
  // The tables read by content (a passage's run options name their files;
  // the fatigue stage gets every passage's cycles).
  std::vector<const TableContract*> tables;
  if (&stage == &SimulateStage())
    tables = {&LinerMomentContract(), &HoldDownRingContract(), &GuideRingEffectiveOffsetsContract()};
  if (&stage == &FatigueStage()) tables = {&SectionCyclesContract()};
  std::vector<const StageDescriptor*> stages = stage.upstream;
  for (const StageDescriptor* producer : AllStages())
    for (const TableContract* table : tables)
      if (std::find(producer->writes.begin(), producer->writes.end(), table) != producer->writes.end() &&
          std::find(stages.begin(), stages.end(), producer) == stages.end())
        stages.push_back(producer);
  return stages;
}

std::vector<std::string> InputFileKeys() {
  std::vector<std::string> keys;
  for (const StageDescriptor* stage : AllStages())
    for (const InputFileKey& file : stage->files) keys.push_back(file.key);
  return keys;
}

}  // namespace simchair
