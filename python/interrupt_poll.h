// Ctrl-C during a long call from Python (issue 31), without global state:
// the work runs on a thread of its own while the calling thread, the GIL
// released, takes the GIL every 100 ms and asks Python whether a signal is
// pending (PyErr_CheckSignals: the main thread's SIGINT). On one it sets the
// flag the work's loops poll (PassageOptions::cancel: the passage stops at
// its next integrator step with core/error.h's Cancelled), waits for the
// work to end and raises the signal's exception (KeyboardInterrupt). On
// another thread than the main one no signal is ever pending: the work runs
// to its end.
#pragma once

#include <atomic>
#include <chrono>
#include <future>
#include <pybind11/pybind11.h>
#include <thread>
#include <type_traits>

#include "core/error.h"

namespace simchair::python {

class InterruptPoll {
 public:
  static constexpr std::chrono::milliseconds kInterval{100};

  const std::atomic<bool>* flag() const { return &cancel_; }

  // Call with the GIL held; work runs without it. Returns work's result or
  // rethrows its exception; a pending signal's exception instead when one came.
  template <class Work>
  std::invoke_result_t<Work> Run(Work&& work) {
    std::packaged_task<std::invoke_result_t<Work>()> task(std::forward<Work>(work));
    auto result = task.get_future();
    bool interrupted = false;
    {
      pybind11::gil_scoped_release release;
      std::thread worker(std::move(task));
      while (result.wait_for(kInterval) != std::future_status::ready) {
        if (interrupted) continue;
        pybind11::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {  // the signal's exception is now set
          interrupted = true;
          cancel_.store(true, std::memory_order_relaxed);
        }
      }
      worker.join();
    }
    if (interrupted) throw pybind11::error_already_set();
    return result.get();
  }

 private:
  std::atomic<bool> cancel_{false};
};

}  // namespace simchair::python
