// Error types shared by every stage.
//
// InputError: something the user gave us is wrong (a file, a key, a value, a
// table). Its message names where (file, key path or line/column), the value
// and what was expected. SolverError: a numerical method did not converge; the
// caller stops and writes nothing. Cancelled: the caller asked a long
// computation to stop (Python's Ctrl-C, python/interrupt_poll.h); nothing is
// written either.
#pragma once

#include <stdexcept>
#include <string>

namespace simchair {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Cancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace simchair
