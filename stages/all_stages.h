// Every stage's declaration (stages/stage_descriptor.h), in the order
// `simchair run` runs them, and what follows from the list: the installation
// keys that name input files (a sweep makes them absolute, the key-map test
// leaves them alone).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "stages/stage_descriptor.h"

namespace simchair {

// Each stage's declaration (beside its code, stages/<name>_stage.cpp).
const StageDescriptor& RingStage();
const StageDescriptor& RubberStage();
const StageDescriptor& FitLinerStage();
const StageDescriptor& CombineStage();
const StageDescriptor& SimulateStage();
const StageDescriptor& FatigueStage();

// ring, rubber, fit-liner, combine, simulate, fatigue.
const std::vector<const StageDescriptor*>& AllStages();

// The stages whose tables `stage` reads: its declared upstream, and the
// producers of the tables it hashes by content instead (simulate reads
// fit-liner's and combine's, fatigue every passage's of simulate). A change
// that reruns one of them reruns `stage`.
std::vector<const StageDescriptor*> StagesReadFrom(const StageDescriptor& stage);

// Whether a change of `key` reruns the stage in some run of the installation
// (a stage run per load case: in the run of some load case).
bool StageReadsKeyInSomeRun(const StageDescriptor& stage, const Installation& installation, const std::string& key);

// Every stage a change of `key` reruns, in run order: those that read it and
// every stage downstream of one (`simchair stages --key`, a sweep's size).
std::vector<const StageDescriptor*> StagesRerunByKey(const Installation& installation, const std::string& key);

// The dotted keys whose value is a path to a file a stage reads
// ("liner.pulltest", "liner.pulltest_geometry").
std::vector<std::string> InputFileKeys();

}  // namespace simchair
