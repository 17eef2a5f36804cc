// The one thread pool of the stages: independent items (the rubber models,
// the passages of a run) on a few threads, with results that do not depend
// on how many.
#pragma once

#include <cstddef>
#include <functional>

namespace simchair {

// Calls body(i) for i = 0 .. n-1 on min(n, jobs) threads (jobs <= 0: one per
// core), the calling thread one of them; items are taken in index order as
// threads come free, and body must be safe to run concurrently for
// different i. after_each(done), if given, runs after every item, failed or
// not, with the number finished so far (for progress), serialised.
// An exception does not stop the other items: when all have run, the one of
// the lowest index is rethrown, whichever thread met it first.
void ParallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& body,
                 const std::function<void(std::size_t done)>& after_each = {});

}  // namespace simchair
