// One passage for Python (issue 31): what `simchair simulate` computes --
// the same checks, the same SimulatePassage (dynamics/passage_simulation.h)
// and the same time-series table as its --full-timeseries output (every
// sample, full doubles, the section A-A stress columns, the round-off
// components zeroed as in the file) -- kept in memory instead of written.
// Pure: no file is written, no global state; safe to run on several threads.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/spring_table.h"
#include "dynamics/passage_summary.h"
#include "stages/simulate_stage.h"

namespace simchair::python {

struct PassageOutcome {
  SpringTable timeseries;    // the columns of timeseries.csv (dynamics/timeseries_table.h), every sample
  PassageSummary summary;
  std::string summary_json;  // summary.json's text (dynamics/passage_summary.h)
};

// RunSimulateStage's checks and passage without its files: InputError and
// SolverError with the CLI's messages.
std::shared_ptr<const PassageOutcome> RunPassage(const Installation& installation, const SimulateOptions& options);

}  // namespace simchair::python
