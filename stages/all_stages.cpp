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

bool StageReadsKeyInSomeRun(const StageDescriptor& stage, const Installation& installation, const std::string& key) {
  if (!RunsPerLoadCase(stage)) return StageReadsKey(stage, installation, {}, key);
  for (const LoadCase& lc : installation.load_cases) {
    StageInputs run;
    run.load_case_id = lc.id;
    if (StageReadsKey(stage, installation, run, key)) return true;
  }
  return false;
}

// AllStages() is in data-flow order: a stage's producers come before it.
std::vector<const StageDescriptor*> StagesRerunByKey(const Installation& installation, const std::string& key) {
  std::vector<const StageDescriptor*> rerun;
  for (const StageDescriptor* stage : AllStages()) {
    bool reruns = StageReadsKeyInSomeRun(*stage, installation, key);
    for (const StageDescriptor* up : StagesReadFrom(*stage))
      reruns = reruns || std::find(rerun.begin(), rerun.end(), up) != rerun.end();
    if (reruns) rerun.push_back(stage);
  }
  return rerun;
}

std::vector<std::string> InputFileKeys() {
  std::vector<std::string> keys;
  for (const StageDescriptor* stage : AllStages())
    for (const InputFileKey& file : stage->files) keys.push_back(file.key);
  return keys;
}

}  // namespace simchair
