// The stages' one thread pool (stages/parallel_for.h): every item once, on
// any number of threads; the failure of the lowest index rethrown after all
// items ran; progress counted once per item.
#include "stages/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace simchair::parallel_for_test {
namespace {

TEST(ParallelFor, RunsEveryItemOnceWhateverTheThreads) {
  for (const int jobs : {0, 1, 2, 7, 100}) {
    std::vector<int> calls(50, 0);
    std::vector<std::size_t> progress;
    ParallelFor(
        calls.size(), jobs, [&](std::size_t i) { ++calls[i]; },
        [&](std::size_t done) { progress.push_back(done); });
    for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i], 1) << "item " << i << ", jobs " << jobs;
    ASSERT_EQ(progress.size(), calls.size()) << "jobs " << jobs;
    for (std::size_t k = 0; k < progress.size(); ++k) EXPECT_EQ(progress[k], k + 1);
  }
  ParallelFor(0, 2, [](std::size_t) { FAIL() << "no item to run"; });
}

TEST(ParallelFor, RethrowsTheLowestFailingIndexAfterAllItemsRan) {
  for (const int jobs : {1, 2, 4}) {
    std::atomic<int> ran{0};
    try {
      ParallelFor(20, jobs, [&](std::size_t i) {
        ++ran;
        if (i == 13 || i == 5) throw std::runtime_error("item " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception, jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 5") << "jobs " << jobs;
    }
    EXPECT_EQ(ran.load(), 20) << "every item runs although two failed, jobs " << jobs;
  }
}

}  // namespace
}  // namespace simchair::parallel_for_test
