// Python values to TOML nodes and back, for Installation.get/set: a bool, an
// int, a float, a str, a list (or tuple) of them, a dict as a table; a TOML
// date or time comes back as its text.
#pragma once

#include <memory>
#include <pybind11/pybind11.h>
#include <toml++/toml.h>

namespace simchair::python {

// TypeError for another Python type.
std::unique_ptr<toml::node> TomlNodeOf(pybind11::handle value);
pybind11::object PythonValueOf(const toml::node& node);

}  // namespace simchair::python
