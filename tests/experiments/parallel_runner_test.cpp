#include "experiments/parallel_runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "experiments/seed_sequence.h"

namespace rcrs::experiments {
namespace {

TEST(ParallelRunner, RunsEveryJobOnceWhateverTheThreadCount) {
  for (unsigned threads : {1u, 2u, 5u}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    std::vector<std::atomic<int>> hits(100);
    std::size_t last_done = 0;
    run_parallel(
        hits.size(), threads, [&](std::size_t i) { hits[i].fetch_add(1); },
        [&](std::size_t done, std::size_t total) {
          EXPECT_EQ(total, 100u);
          EXPECT_EQ(done, last_done + 1);
          last_done = done;
        });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
    EXPECT_EQ(last_done, 100u);
  }
}

TEST(ParallelRunner, RethrowsTheFirstError) {
  EXPECT_THROW(run_parallel(50, 2,
                            [](std::size_t i) {
                              if (i == 7) throw std::runtime_error("job 7");
                            }),
               std::runtime_error);
  EXPECT_NO_THROW(run_parallel(0, 2, [](std::size_t) { FAIL(); }));
}

TEST(SeedSequence, DerivedSeedsAreStableAndDistinct) {
  EXPECT_EQ(derive_seed(1, {2, 3}), derive_seed(1, {2, 3}));
  EXPECT_NE(derive_seed(1, {2, 3}), derive_seed(1, {3, 2}));
  EXPECT_NE(derive_seed(1, {2, 3}), derive_seed(2, {2, 3}));
  EXPECT_NE(derive_seed(1, {2}), derive_seed(1, {2, 0}));
  // A fixed value: the stream must not change silently between versions (results would move).
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
}

}  // namespace
}  // namespace rcrs::experiments
