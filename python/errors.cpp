#include "python/errors.h"

#include <regex>

#include "core/error.h"

namespace simchair::python {
namespace py = pybind11;
namespace {

// Leaked on purpose: the translator may run until the interpreter ends, and
// a static py::object would be released after it.
PyObject* g_input_error = nullptr;
PyObject* g_solver_error = nullptr;

struct MessageParts {
  py::object key = py::none(), value = py::none(), expected = py::none();
};

// "<file>: <key>: got <value>, expected <expectation>" -> its parts; the
// parts a message does not have stay None.
MessageParts Parse(const std::string& message) {
  static const std::regex form(R"(^(.*?): ([A-Za-z_][\w.\[\]\-"]*): (.*)$)");
  static const std::regex got(R"(^got (.*?), expected )");
  MessageParts parts;
  std::smatch m;
  if (!std::regex_match(message, m, form)) return parts;
  parts.key = py::str(m[2].str());
  const std::string rest = m[3].str();
  std::smatch g;
  if (std::regex_search(rest, g, got)) parts.value = py::str(g[1].str());
  if (const std::size_t at = rest.find("expected "); at != std::string::npos) parts.expected = py::str(rest.substr(at));
  return parts;
}

void SetInputError(const std::string& message, const MessageParts& parts) {
  py::object error = py::reinterpret_borrow<py::object>(g_input_error)(message);
  error.attr("key") = parts.key;
  error.attr("value") = parts.value;
  error.attr("expected") = parts.expected;
  PyErr_SetObject(g_input_error, error.ptr());
}

}  // namespace

void ThrowInputError(const std::string& message, const std::string& key, py::object value) {
  MessageParts parts = Parse(message);
  parts.key = py::str(key);
  parts.value = value;
  SetInputError(message, parts);
  throw py::error_already_set();
}

void RegisterErrors(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "_simchair.InputError",
      "Bad input: the message names the file, the key, the value and what was expected (the CLI's exit 2). "
      "Attributes key, value, expected (None where the message has none).",
      PyExc_ValueError, nullptr);
  g_solver_error = PyErr_NewExceptionWithDoc("_simchair.SolverError",
                                             "A solver did not converge (the CLI's exit 3); nothing was written.",
                                             PyExc_RuntimeError, nullptr);
  m.attr("InputError") = py::handle(g_input_error);
  m.attr("SolverError") = py::handle(g_solver_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      SetInputError(e.what(), Parse(e.what()));
    } catch (const SolverError& e) {
      PyErr_SetString(g_solver_error, e.what());
    } catch (const Cancelled& e) {  // a cancel flag set without a pending signal's exception
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace simchair::python
