// simchair's errors as Python exceptions (issue 31): InputError (a ValueError)
// with the CLI's message and, where the message has them, the key, the value
// and what was expected ("<file>: <key>: got <value>, expected <...>", the
// installation reader's form); SolverError (a RuntimeError) for a solver
// that did not converge.
#pragma once

#include <pybind11/pybind11.h>
#include <string>

namespace simchair::python {

void RegisterErrors(pybind11::module_& m);

// Raises simchair.InputError for `message` with `key` and `value` given
// (Installation.set: the key set and the value given, whatever the message).
[[noreturn]] void ThrowInputError(const std::string& message, const std::string& key, pybind11::object value);

}  // namespace simchair::python
