#include "python/passage_call.h"

#include <sstream>

#include "dynamics/section_stress_history.h"
#include "dynamics/timeseries_table.h"

namespace simchair::python {

std::shared_ptr<const PassageOutcome> RunPassage(const Installation& installation, const SimulateOptions& options) {
  // As RunSimulateStage (stages/simulate_stage.cpp), in its order, on the
  // stage's inputs value and upstream cut from the installation.
  CheckRopeSpeed(options.speed_m_per_s, "--speed");
  const SimulateStageInputs inputs = SimulateStageInputs::From(installation, options.load_case_id);
  const SimulateUpstream upstream = SimulateUpstream::From(installation);
  const PassageTables tables = ReadPassageTables(options);
  CheckTablesFitInstallation(upstream, options, tables);
  SectionAaCriticalPoints(inputs.grip.section_aa);
  const std::string input_hash = SimulateStageInputHash(inputs, options);
  PassageSimulation simulation = SimulatePassage(inputs, options, tables);
  simulation.summary.input_hash = input_hash;

  auto outcome = std::make_shared<PassageOutcome>();
  TableMetadata metadata = NewTableMetadata("simchair simulate", input_hash);
  metadata.entries.push_back({"load_case", std::to_string(simulation.summary.load_case_id)});
  std::ostringstream speed;
  speed << simulation.summary.speed_m_per_s;
  metadata.entries.push_back({"speed_m_per_s", speed.str()});
  metadata.entries.push_back({"axes", "C, MC: body 1 on body 2 at C, body-1 axes; C2, MC2: body-2 axes; "
                                      "A, MA: rope on grip at A, body-1 axes; AA: section A-A, normal z1"});
  SpringTable timeseries = TimeseriesTable(simulation.result, metadata);
  if (inputs.grip.section_aa.described)
    AppendSectionStressColumns(SectionStressesOver(inputs.grip.section_aa, simulation.result), &timeseries);
  outcome->timeseries = std::move(timeseries);  // every sample, as --full-timeseries (EveryNthRow... of stride 1)
  ZeroRoundOffComponents(&outcome->timeseries);
  outcome->summary_json = SummaryJson(simulation.summary);
  outcome->summary = std::move(simulation.summary);
  return outcome;
}

}  // namespace simchair::python
