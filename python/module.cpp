// The `_simchair` extension module (issue 31): the installation handle, the
// table type, the stages, the passage and the commands; the package
// `simchair` (python/simchair/) is its Python face. docs/python.md.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/error.h"
#include "core/process_tuning.h"
#include "python/errors.h"
#include "python/installation_handle.h"
#include "python/table_binding.h"
#include "python/toml_values.h"
#include "simchair/version.h"

namespace simchair::python {
void RegisterStageFunctions(pybind11::module_& m);  // stage_bindings.cpp

namespace py = pybind11;
namespace {

py::object Get(const InstallationHandle& h, const std::string& key) {
  const toml::node* node = h.Find(key);
  if (node == nullptr) throw py::key_error(h.source().string() + ": " + key + ": not in the file");
  return PythonValueOf(*node);
}

// The reader's refusal as InputError with the key set and the value given.
InstallationHandle With(const InstallationHandle& h, const std::string& key, const py::object& value) {
  const std::unique_ptr<toml::node> node = TomlNodeOf(value);
  try {
    return h.With(key, *node);
  } catch (const InputError& e) {
    ThrowInputError(e.what(), key, value);
  }
}

void RegisterInstallation(py::module_& m) {
  py::class_<InstallationHandle>(m, "_Installation", "an installation (use simchair.Installation)")
      .def_static("load", &InstallationHandle::Load, py::arg("path"))
      .def("get", &Get, py::arg("key"))
      .def("with_value", &With, py::arg("key"), py::arg("value"))
      .def("text", &InstallationHandle::Text)
      .def("save", &InstallationHandle::Save, py::arg("path"))
      .def("stage_hashes", &InstallationHandle::StageHashes, py::arg("tables_dir"))
      .def_property_readonly("source", &InstallationHandle::source)
      .def_property_readonly("edited", &InstallationHandle::edited)
      .def_property_readonly("name", [](const InstallationHandle& h) { return h.installation().name; })
      .def_property_readonly("load_case_ids",
                             [](const InstallationHandle& h) {
                               std::vector<int> ids;
                               for (const LoadCase& lc : h.installation().load_cases) ids.push_back(lc.id);
                               return ids;
                             })
      .def_property_readonly("speeds", [](const InstallationHandle& h) { return h.installation().rope.speeds_m_per_s; })
      .def_property_readonly("speed", [](const InstallationHandle& h) { return h.installation().rope.speed_m_per_s; })
      .def_property_readonly("warnings", [](const InstallationHandle& h) { return h.installation().warnings; });
}

}  // namespace

PYBIND11_MODULE(_simchair, m) {
  m.doc() = "simchair's C++ core (issue 31); use the package simchair";
  m.attr("__version__") = kVersion;
  // The allocator settings every simchair program starts with (core/
  // process_tuning.h), so that a stage from Python runs as from the CLI;
  // process-wide, as for the CLI: glibc's thresholds and a grown heap.
  TuneAllocatorForLargeSolves();
  RegisterErrors(m);
  RegisterInstallation(m);
  RegisterTable(m);
  RegisterStageFunctions(m);
}

}  // namespace simchair::python
