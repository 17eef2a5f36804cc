// Process-wide allocator settings for the large sparse solves (the rubber
// stage's UMFPACK factorisations, the ring's CHOLMOD solves). Every program
// of the project calls it first -- the simchair executable, every test
// program (tests/support/test_main.cpp) and every benchmark -- so that the
// CLI, the tests and the benches run the same allocator and their timings
// compare (issue 16: before, only the CLI was tuned).
//
// What it does and why (glibc's malloc; a no-op in effect under the
// sanitizers, which bring their own allocator):
//  - M_MMAP_THRESHOLD and M_TRIM_THRESHOLD at 1 GB: UMFPACK allocates and
//    frees its numeric workspace (tens of MB) at every factorisation of the
//    frictional rubber tangent; glibc served blocks that large by mmap and
//    unmapped them on free, so every Newton iteration faulted its workspace
//    in again (a third of the rubber stage's CPU time, measured with perf).
//  - The main heap grown once by a 64 MB pad and advised for transparent huge
//    pages (THP "madvise", Debian's default): a fresh process faults in every
//    4 kB page it touches, ~5 us each; `simchair ring` spent ~10 of its ~50 ms
//    on that, 39 ms with 2 MB pages (perf stat, 2 x 20 runs). RSS grows only
//    by the pages touched.
#pragma once

namespace simchair {

void TuneAllocatorForLargeSolves();

}  // namespace simchair
