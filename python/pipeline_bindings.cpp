// `simchair run`, `sweep` and `compare` as Python functions (issue 31): the
// commands' entry points (pipeline/end_to_end_run.h, design_sweep.h,
// design_compare.h) on an installation file, with the GIL released. The
// Python package saves an edited installation to a file first: a run keeps
// the file it was run with (installation.toml) and a sweep edits its text.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/installation.h"
#include "core/log.h"
#include "pipeline/design_compare.h"
#include "pipeline/design_sweep.h"
#include "pipeline/end_to_end_run.h"
#include "python/interrupt_poll.h"

namespace simchair::python {
namespace py = pybind11;
namespace fs = std::filesystem;
namespace {

Log LogOf(bool verbose) { return Log(verbose ? Log::Level::kVerbose : Log::Level::kQuiet); }

py::dict Run(const fs::path& installation_file, const fs::path& out, const py::dict& a) {
  RunOptions o;
  o.out_dir = out;
  o.force = a["force"].cast<bool>();
  o.jobs = a["jobs"].cast<int>();
  o.speeds_m_per_s = a["speeds"].cast<std::vector<double>>();
  o.load_case_ids = a["load_cases"].cast<std::vector<int>>();
  o.write_report = a["report"].cast<bool>();
  o.full_timeseries = a["full_timeseries"].cast<bool>();
  o.timeseries_format = a["timeseries_format"].cast<std::string>();
  o.allow_tension_extrapolation = a["allow_tension_extrapolation"].cast<bool>();
  o.extend_rubber_curves = a["extend_rubber_curves"].cast<bool>();
  const bool verbose = a["verbose"].cast<bool>();
  InterruptPoll poll;  // Ctrl-C: the run stops at its next rubber increment, passage step or stage
  o.cancel = poll.flag();
  const RunOutcome outcome = poll.Run([&] {
    const Installation installation = LoadInstallation(installation_file);
    return RunEndToEnd(installation, o, LogOf(verbose));
  });
  py::list stages;
  for (const StageOutcome& s : outcome.stages) stages.append(py::make_tuple(s.stage, s.reused, s.elapsed_s));
  py::dict result;
  result["stages"] = stages;
  result["summary_csv"] = outcome.summary_csv;
  result["report_html"] = outcome.report_html;
  result["passages_beyond_curves"] = outcome.passages_beyond_curves;
  result["rubber_extensions"] = outcome.rubber_extensions;
  return result;
}

fs::path Sweep(const fs::path& installation_file, const std::vector<std::string>& keys,
               const std::vector<std::vector<double>>& values, const std::vector<int>& load_cases, const fs::path& out,
               int jobs, bool verbose) {
  SweepGrid grid;
  grid.keys = keys;
  grid.values = values;
  grid.load_case_ids = load_cases;
  InterruptPoll poll;  // Ctrl-C: as run's, and before each point
  return poll.Run([&] { return RunSweep(installation_file, grid, ShardSpec{1, 1}, out, jobs, LogOf(verbose), poll.flag()); });
}

std::string Compare(const fs::path& a, const fs::path& b, const fs::path& out, bool common_only, bool verbose) {
  CompareOptions options;
  options.report_dir = out;
  options.common_only = common_only;
  py::gil_scoped_release release;
  return CompareRuns(a, b, options, LogOf(verbose));
}

}  // namespace

void RegisterPipelineFunctions(py::module_& m) {
  m.def("_run", &Run, py::arg("installation_file"), py::arg("out"), py::arg("arguments"));
  m.def("_sweep", &Sweep, py::arg("installation_file"), py::arg("keys"), py::arg("values"), py::arg("load_cases"),
        py::arg("out"), py::arg("jobs"), py::arg("verbose"));
  m.def("_compare", &Compare, py::arg("a"), py::arg("b"), py::arg("out"), py::arg("common_only"), py::arg("verbose"));
}

}  // namespace simchair::python
