#include "blocks/sources/constant.h"

#include <gtest/gtest.h>

#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(Constant, OutputsItsValueWithTheValuesWidth) {
  const Constant block(Vec({1.5, -2, 0}));
  ASSERT_EQ(block.num_inputs(), 0);
  EXPECT_EQ(block.output_port(0).width, 3);
  EXPECT_FALSE(block.output_port(0).feedthrough.all());
  ExpectVectorNear(BlockHarness(block).SetTime(7).Output(0), Vec({1.5, -2, 0}));
}

TEST(Constant, ScalarAndParameterForms) {
  EXPECT_EQ(BlockHarness(Constant(4.25)).OutputValue(0), 4.25);
  const Constant from_parameters(Parameters{{"value", std::vector<double>{3, 4}}});
  ExpectVectorNear(BlockHarness(from_parameters).Output(0), Vec({3, 4}));
}

TEST(Constant, RejectsAnEmptyValue) {
  ExpectParameterError([] { Constant{Eigen::VectorXd()}; }, "value", "at least one element");
}

}  // namespace
}  // namespace blocksim
