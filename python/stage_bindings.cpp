// simchair's stages and passages as Python functions (issue 31): each calls
// the stage's public entry point (stages/*.h) or the passage of
// python/passage_call.h with the GIL released, on the installation value
// the handle held when the call began (a set() on another thread meanwhile
// makes a new value and leaves this one alone).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "python/installation_handle.h"
#include "python/interrupt_poll.h"
#include "python/passage_call.h"
#include "python/table_binding.h"
#include "stages/combine_stage.h"
#include "stages/fit_liner_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/simulate_stage.h"
#include "stages/table_contract.h"

namespace simchair::python {
void RegisterPipelineFunctions(pybind11::module_& m);  // pipeline_bindings.cpp

namespace py = pybind11;
namespace fs = std::filesystem;
namespace {

Log LogOf(bool verbose) { return Log(verbose ? Log::Level::kVerbose : Log::Level::kQuiet); }

py::dict Tables(const fs::path& dir, std::initializer_list<const TableContract*> contracts) {
  py::dict tables;
  for (const TableContract* c : contracts) {
    std::string name = c->file.substr(0, c->file.rfind('.'));
    tables[py::str(name)] = ReadTableFile(dir / c->file);
  }
  return tables;
}

py::dict Ring(const InstallationHandle& h, const fs::path& out, bool plot, bool verbose) {
  const auto inst = h.shared_installation();
  {
    py::gil_scoped_release release;
    RingStageOptions options;
    options.plot = plot;
    RunRingStage(*inst, out, LogOf(verbose), options);
  }
  return Tables(out, {&GuideRingK1Contract()});
}

py::dict Rubber(const InstallationHandle& h, const fs::path& out, int jobs, bool verbose) {
  const auto inst = h.shared_installation();
  InterruptPoll poll;  // Ctrl-C: every rubber model stops before its next increment
  const RubberStageInputs inputs = RubberStageInputs::From(*inst);
  poll.Run([&] { RunRubberStage(inputs, out, LogOf(verbose), jobs, poll.flag()); });
  return Tables(out, {&HoldDownInsertContract(), &GuideRingCushionContract()});
}

py::dict FitLiner(const InstallationHandle& h, const fs::path& out, bool allow_tension_extrapolation, bool verbose) {
  const auto inst = h.shared_installation();
  {
    py::gil_scoped_release release;
    FitLinerOptions options;
    options.allow_far_tension_extrapolation = allow_tension_extrapolation;
    RunFitLinerStage(*inst, out, LogOf(verbose), options);
  }
  return Tables(out, {&LinerMomentContract()});
}

py::dict Combine(const InstallationHandle& h, const fs::path& tables, const fs::path& out, bool verbose) {
  const auto inst = h.shared_installation();
  {
    py::gil_scoped_release release;
    RunCombineStage(*inst, CombineInputs::InDirectory(tables), out, LogOf(verbose));
  }
  return Tables(out, {&GuideRingEffectiveContract(), &GuideRingEffectiveGridContract(),
                      &GuideRingEffectiveOffsetsContract(), &HoldDownRingContract()});
}

std::optional<double> Radians(const std::optional<double>& degrees) {
  if (!degrees) return std::nullopt;
  return *degrees * M_PI / 180.0;
}

std::string Number(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

// The options `simchair simulate --full-timeseries --no-plot` makes of the
// same arguments (pipeline/command_simulate.cpp), its checks and messages
// with the argument's Python name.
SimulateOptions PassageOptionsOf(const py::dict& a) {
  SimulateOptions o;
  o.load_case_id = a["load_case"].cast<int>();
  o.speed_m_per_s = a["speed"].cast<double>();
  o.liner_table = a["liner_table"].cast<fs::path>();
  o.hold_down_table = a["hold_down_table"].cast<fs::path>();
  o.guide_ring_table = a["guide_ring_table"].cast<fs::path>();
  o.hold_down_ring_on = a["hold_down_ring"].cast<bool>();
  o.guide_ring_on = a["guide_ring"].cast<bool>();
  o.lift_m = a["lift"].cast<std::optional<double>>();
  const auto phi0_deg = a["phi0_deg"].cast<std::optional<double>>();
  if (phi0_deg && !(std::abs(*phi0_deg) <= kMaximumPhi0_deg))
    throw InputError("phi0_deg = " + Number(*phi0_deg) + " deg: expected an initial side swing in [-" +
                     Number(kMaximumPhi0_deg) + ", " + Number(kMaximumPhi0_deg) +
                     "] deg (the limit of the installation file's phi0_deg)");
  o.phi0_rad = Radians(phi0_deg);
  o.beta0_rad = Radians(a["beta0_deg"].cast<std::optional<double>>());
  o.chi0_rad = Radians(a["chi0_deg"].cast<std::optional<double>>());
  const auto dt_out = a["dt_out"].cast<std::optional<double>>();
  if (dt_out && !(*dt_out > 0.0 && std::isfinite(*dt_out)))
    throw InputError("dt_out = " + Number(*dt_out) +
                     " s: expected a positive output interval in s (default [simulation] output_interval, "
                     "else 0.001)");
  o.output_interval_s = dt_out.value_or(0.0);
  o.entry_swing_phases = a["entry_swing_phases"].cast<std::optional<int>>();
  if (o.entry_swing_phases && (*o.entry_swing_phases < 0 || *o.entry_swing_phases > SimulationControls::kMaxEntrySwingPhases))
    throw InputError("entry_swing_phases = " + std::to_string(*o.entry_swing_phases) + ": expected 0 .. " +
                     std::to_string(SimulationControls::kMaxEntrySwingPhases));
  o.accept_table_mismatch = a["accept_table_mismatch"].cast<bool>();
  o.full_timeseries = true;
  o.write_plots = false;
  return o;
}

std::shared_ptr<const PassageOutcome> Simulate(const InstallationHandle& h, const py::dict& arguments) {
  SimulateOptions options = PassageOptionsOf(arguments);
  const auto inst = h.shared_installation();
  InterruptPoll poll;  // Ctrl-C: the passage stops at its next step
  options.cancel = poll.flag();
  return poll.Run([&] { return RunPassage(*inst, options); });
}

void RegisterPassage(py::module_& m) {
  py::class_<PassageOutcome, std::shared_ptr<PassageOutcome>>(m, "_Passage", "one passage (use simchair.Passage)")
      .def_property_readonly("timeseries",
                             [](const std::shared_ptr<PassageOutcome>& p) {
                               // shares the passage's storage: the table keeps the passage alive
                               return TableHandle{std::shared_ptr<const SpringTable>(p, &p->timeseries), {}};
                             })
      .def_property_readonly("summary_json", [](const PassageOutcome& p) { return p.summary_json; });
}

}  // namespace

void RegisterStageFunctions(py::module_& m) {
  m.def("_ring", &Ring, py::arg("inst"), py::arg("out"), py::arg("plot"), py::arg("verbose"));
  m.def("_rubber", &Rubber, py::arg("inst"), py::arg("out"), py::arg("jobs"), py::arg("verbose"));
  m.def("_fit_liner", &FitLiner, py::arg("inst"), py::arg("out"), py::arg("allow_tension_extrapolation"),
        py::arg("verbose"));
  m.def("_combine", &Combine, py::arg("inst"), py::arg("tables"), py::arg("out"), py::arg("verbose"));
  RegisterPassage(m);
  m.def("_simulate", &Simulate, py::arg("inst"), py::arg("arguments"));
  RegisterPipelineFunctions(m);
}

}  // namespace simchair::python
