#include "blocks/sources/clock.h"

#include <gtest/gtest.h>

#include "core/block_harness.h"

namespace blocksim {
namespace {

TEST(Clock, OutputsTheTimeInSeconds) {
  const Clock clock;
  EXPECT_EQ(clock.output_port(0).unit, "s");
  BlockHarness h(clock);
  EXPECT_EQ(h.SetTime(0).OutputValue(0), 0);
  EXPECT_EQ(h.SetTime(3.75).OutputValue(0), 3.75);
}

}  // namespace
}  // namespace blocksim
