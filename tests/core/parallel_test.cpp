// SPDX-License-Identifier: MIT
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace auvplan {
namespace {

TEST(ParallelFor, EveryIndexRunsExactlyOnceForAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    std::vector<int> hits(101, 0);
    parallel_for(hits.size(), threads, [&](std::size_t i) { hits[i] += 1; });
    for (int h : hits) EXPECT_EQ(h, 1) << "threads=" << threads;
  }
}

TEST(ParallelFor, RethrowsTheTaskException) {
  EXPECT_THROW(parallel_for(50, 2,
                            [](std::size_t i) {
                              if (i == 17) throw std::runtime_error("task 17");
                            }),
               std::runtime_error);
}

TEST(ParallelFor, ZeroTasksIsFine) {
  parallel_for(0, 4, [](std::size_t) { FAIL(); });
}

}  // namespace
}  // namespace auvplan
