// A simchair table in Python (issue 31): a SpringTable (core/spring_table.h)
// kept alive by a shared_ptr, its columns returned as read-only NumPy arrays
// that point into it without copying (Eigen's column-major storage keeps a
// column contiguous); each array's base owns a reference to the table, so
// an array outlives the Table object and the call that made it.
#pragma once

#include <filesystem>
#include <memory>
#include <pybind11/pybind11.h>

#include "core/spring_table.h"

namespace simchair::python {

struct TableHandle {
  std::shared_ptr<const SpringTable> table;
  std::filesystem::path file;  // where it was read from; empty: made in memory
};

// The table read from `file` with the contract's checks (stages/table_contract.h).
TableHandle ReadTableFile(const std::filesystem::path& file);

void RegisterTable(pybind11::module_& m);

}  // namespace simchair::python
