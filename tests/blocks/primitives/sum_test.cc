#include "blocks/math/sum.h"

#include <gtest/gtest.h>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(Sum, OneInputPerSignNamedInOrder) {
  const Sum sum(SumSettings{.signs = "+-+", .width = 2});
  ASSERT_EQ(sum.num_inputs(), 3);
  EXPECT_EQ(sum.input_port(0).name, "u1");
  EXPECT_EQ(sum.input_port(2).name, "u3");
  EXPECT_EQ(sum.input_port(1).width, 2);
  BlockHarness h(sum);
  h.SetInput(0, Vec({1, 2})).SetInput(1, Vec({3, 5})).SetInput(2, Vec({10, 20}));
  // [1 - 3 + 10, 2 - 5 + 20] = [8, 17]
  ExpectVectorNear(h.Output(0), Vec({8, 17}));
}

TEST(Sum, FromParameters) {
  const auto sum = StandardBlocks().Make("Sum", {{"signs", std::string("-+")}, {"width", 1.0}});
  EXPECT_EQ(BlockHarness(*sum).SetInput(0, 4.0).SetInput(1, 1.5).OutputValue(0), -2.5);
}

TEST(Sum, RejectsBadSignsAndWidths) {
  ExpectParameterError([] { Sum(SumSettings{.signs = ""}); }, "signs", "per input");
  ExpectParameterError([] { Sum(SumSettings{.signs = "+*"}); }, "signs",
                       "may hold only '+' or '-'");
  ExpectParameterError([] { Sum(SumSettings{.width = 0}); }, "width", "must be at least 1");
}

}  // namespace
}  // namespace blocksim
