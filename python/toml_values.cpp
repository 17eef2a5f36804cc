#include "python/toml_values.h"

#include <sstream>

namespace simchair::python {
namespace py = pybind11;

std::unique_ptr<toml::node> TomlNodeOf(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return std::make_unique<toml::value<bool>>(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) return std::make_unique<toml::value<int64_t>>(value.cast<int64_t>());
  if (py::isinstance<py::float_>(value)) return std::make_unique<toml::value<double>>(value.cast<double>());
  if (py::isinstance<py::str>(value)) return std::make_unique<toml::value<std::string>>(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    auto table = std::make_unique<toml::table>();
    for (auto [k, v] : value.cast<py::dict>()) table->insert_or_assign(py::str(k).cast<std::string>(), *TomlNodeOf(v));
    return table;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    auto array = std::make_unique<toml::array>();
    for (py::handle item : value) array->push_back(*TomlNodeOf(item));
    return array;
  }
  // numpy scalars and other numbers
  if (py::hasattr(value, "__index__")) return std::make_unique<toml::value<int64_t>>(value.cast<int64_t>());
  if (py::hasattr(value, "__float__")) return std::make_unique<toml::value<double>>(value.cast<double>());
  throw py::type_error("expected a bool, int, float, str, list or dict, got " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>());
}

py::object PythonValueOf(const toml::node& node) {
  if (auto v = node.value_exact<bool>()) return py::bool_(*v);
  if (auto v = node.value_exact<int64_t>()) return py::int_(*v);
  if (auto v = node.value_exact<double>()) return py::float_(*v);
  if (auto v = node.value_exact<std::string>()) return py::str(*v);
  if (const toml::array* array = node.as_array()) {
    py::list list;
    for (const toml::node& item : *array) list.append(PythonValueOf(item));
    return list;
  }
  if (const toml::table* table = node.as_table()) {
    py::dict dict;
    for (const auto& [k, v] : *table) dict[py::str(std::string(k.str()))] = PythonValueOf(v);
    return dict;
  }
  std::ostringstream text;
  node.visit([&](const auto& value) { text << value; });
  return py::str(text.str());
}

}  // namespace simchair::python
