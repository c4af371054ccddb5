#include "blocks/sources/constant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(Constant, OutputsItsValueWithTheValuesWidth) {
  const Constant block(ConstantSettings{.value = {1.5, -2, 0}});
  ASSERT_EQ(block.num_inputs(), 0);
  EXPECT_EQ(block.output_port(0).width, 3);
  EXPECT_FALSE(block.output_port(0).feedthrough.all());
  ExpectVectorNear(BlockHarness(block).SetTime(7).Output(0), Vec({1.5, -2, 0}));
}

TEST(Constant, ScalarAndParameterForms) {
  EXPECT_EQ(BlockHarness(Constant(ConstantSettings{.value = {4.25}})).OutputValue(0), 4.25);
  // A number stands for a one-element vector.
  EXPECT_EQ(BlockHarness(*StandardBlocks().Make("Constant", {{"value", 2.5}})).OutputValue(0), 2.5);
  const auto from_parameters =
      StandardBlocks().Make("Constant", {{"value", std::vector<double>{3, 4}}});
  ExpectVectorNear(BlockHarness(*from_parameters).Output(0), Vec({3, 4}));
}

TEST(Constant, RejectsAnEmptyValue) {
  ExpectParameterError([] { Constant(ConstantSettings{.value = {}}); }, "value",
                       "at least one element");
}

TEST(Constant, RejectsAValueThatIsNotFinite) {
  ExpectParameterError(
      [] {
        Constant(ConstantSettings{.value = {1, NAN}});
      },
      "value", "must be finite in every element, got [1 nan]");
  ExpectParameterError([] { Constant(ConstantSettings{.value = {INFINITY}}); }, "value",
                       "must be finite");
}

}  // namespace
}  // namespace blocksim
