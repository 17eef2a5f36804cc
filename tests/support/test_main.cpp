// The main of every test program: the allocator settings of the simchair
// executable and the benchmarks (core/process_tuning.h), then GoogleTest, so
// that the tests run the same allocator as the CLI they check.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/process_tuning.h"

int main(int argc, char** argv) {
  simchair::TuneAllocatorForLargeSolves();
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}
