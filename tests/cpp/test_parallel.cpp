#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "cgaprt/rotation/parallel.hpp"

TEST(ParallelFor, CoversEveryIndexOnce) {
  std::vector<std::atomic<int>> hits(1001);
  cgaprt::parallel_for(hits.size(), 2, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t i = b; i < e; ++i) hits[i]++;
  });
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(ParallelFor, RethrowsWorkerErrors) {
  EXPECT_THROW(cgaprt::parallel_for(10, 2,
                                    [](std::size_t b, std::size_t, int) {
                                      if (b > 0) throw std::runtime_error("boom");
                                    }),
               std::runtime_error);
}
