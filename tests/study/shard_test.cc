#include "core/study/shard.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/base/errors.h"

namespace blocksim {
namespace {

TEST(ShardTest, ShardsAreContiguousAndBalanced) {
  EXPECT_EQ(Shard(10, 0, 3), (RunRange{0, 3}));
  EXPECT_EQ(Shard(10, 1, 3), (RunRange{3, 6}));
  EXPECT_EQ(Shard(10, 2, 3), (RunRange{6, 10}));
  EXPECT_EQ(Shard(7, 0, 1), (RunRange{0, 7}));
}

TEST(ShardTest, ShardsCoverEveryRunExactlyOnce) {
  for (const int runs : {0, 1, 2, 5, 17, 100, 1001, 1000000}) {
    for (const int n : {1, 2, 3, 7, 16, 200}) {
      std::vector<int> hits(runs, 0);
      int next = 0;
      int smallest = runs;
      int largest = 0;
      for (int k = 0; k < n; ++k) {
        const RunRange shard = Shard(runs, k, n);
        ASSERT_EQ(shard.begin, next) << runs << " runs, shard " << k << " of " << n;
        for (int run = shard.begin; run < shard.end; ++run) ++hits[run];
        next = shard.end;
        smallest = std::min(smallest, shard.size());
        largest = std::max(largest, shard.size());
      }
      EXPECT_EQ(next, runs);
      for (int run = 0; run < runs; ++run) ASSERT_EQ(hits[run], 1) << run;
      EXPECT_LE(largest - smallest, 1) << runs << " runs in " << n;
    }
  }
}

TEST(ShardTest, MoreShardsThanRunsLeavesSomeEmpty) {
  EXPECT_EQ(Shard(2, 0, 4).size(), 0);
  EXPECT_EQ(Shard(2, 1, 4), (RunRange{0, 1}));
  EXPECT_EQ(Shard(2, 3, 4), (RunRange{1, 2}));
}

TEST(ShardTest, BadShardsThrow) {
  EXPECT_THROW(Shard(10, 3, 3), Error);
  EXPECT_THROW(Shard(10, -1, 3), Error);
  EXPECT_THROW(Shard(10, 0, 0), Error);
  EXPECT_THROW(Shard(-1, 0, 1), Error);
}

}  // namespace
}  // namespace blocksim
