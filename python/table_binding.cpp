#include "python/table_binding.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/column_unit.h"
#include "core/error.h"
#include "stages/table_contract.h"

namespace simchair::python {
namespace py = pybind11;
namespace {

// A capsule owning one more reference to the table: the arrays' base.
py::capsule Owner(const std::shared_ptr<const SpringTable>& table) {
  auto* owner = new std::shared_ptr<const SpringTable>(table);
  return py::capsule(owner, [](void* p) { delete static_cast<std::shared_ptr<const SpringTable>*>(p); });
}

py::array ReadOnly(py::array array) {
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

py::array Column(const TableHandle& h, const std::string& name) {
  const SpringTable& t = *h.table;
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  if (it == t.columns.end()) throw py::key_error(name + ": not a column of the table");
  const Eigen::Index j = it - t.columns.begin();
  const double* data = t.values.data() + j * t.values.rows();
  return ReadOnly(py::array_t<double>({t.values.rows()}, {sizeof(double)}, data, Owner(h.table)));
}

// rows x columns, Fortran order: the table's own storage.
py::array Matrix(const TableHandle& h) {
  const SpringTable& t = *h.table;
  const auto rows = static_cast<py::ssize_t>(t.values.rows()), cols = static_cast<py::ssize_t>(t.values.cols());
  return ReadOnly(py::array_t<double>({rows, cols}, {static_cast<py::ssize_t>(sizeof(double)),
                                                      rows * static_cast<py::ssize_t>(sizeof(double))},
                                      t.values.data(), Owner(h.table)));
}

}  // namespace

TableHandle ReadTableFile(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.minimum_rows = 0;
  for (const TableContract* contract :
       {&GuideRingK1Contract(), &HoldDownInsertContract(), &GuideRingCushionContract(), &LinerMomentContract(),
        &GuideRingEffectiveContract(), &GuideRingEffectiveGridContract(), &GuideRingEffectiveOffsetsContract(),
        &HoldDownRingContract(), &SectionCyclesContract(), &PassageDamageContract()})
    if (contract->file == name) options = contract->ReadOptions();
  return {std::make_shared<const SpringTable>(ReadSpringTable(file, options)), file};
}

void RegisterTable(py::module_& m) {
  py::class_<TableHandle>(m, "_Table", "a simchair table (use simchair.Table)")
      .def_property_readonly("columns", [](const TableHandle& h) { return h.table->columns; })
      .def_property_readonly("rows", [](const TableHandle& h) { return h.table->values.rows(); })
      .def_property_readonly("file", [](const TableHandle& h) { return h.file; })
      .def_property_readonly("metadata",
                             [](const TableHandle& h) {
                               const TableMetadata& md = h.table->metadata;
                               py::list entries;
                               entries.append(py::make_tuple("producer", md.producer));
                               entries.append(py::make_tuple("version", md.version));
                               entries.append(py::make_tuple("input_hash", md.input_hash));
                               for (const auto& [key, value] : md.entries) entries.append(py::make_tuple(key, value));
                               return entries;
                             })
      .def("column", &Column, "the column as a read-only array sharing the table's memory")
      .def("matrix", &Matrix, "rows x columns, read-only, sharing the table's memory");
  m.def("unit_of_column", &UnitOfColumn, "the unit a simchair column name carries ('MC_y_Nm' -> 'N*m')");
  m.def("read_table", &ReadTableFile, "reads a simchair table (CSV with # metadata)");
}

}  // namespace simchair::python
