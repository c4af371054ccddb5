#include "blocks/math/product.h"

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

TEST(Product, MultipliesAndDividesElementByElement) {
  const Product product(ProductSettings{.ops = "*/*", .width = 2});
  ASSERT_EQ(product.num_inputs(), 3);
  BlockHarness h(product);
  h.SetInput(0, Vec({6, 2})).SetInput(1, Vec({3, 4})).SetInput(2, Vec({0.5, 10}));
  // [6 / 3 * 0.5, 2 / 4 * 10] = [1, 5]
  ExpectVectorNear(h.Output(0), Vec({1, 5}));
}

TEST(Product, DefaultsToTwoFactors) {
  const Product product(ProductSettings{});
  EXPECT_EQ(BlockHarness(product).SetInput(0, -1.5).SetInput(1, 4.0).OutputValue(0), -6);
}

TEST(Product, DivisionByZeroIsInfiniteForTheSimulatorToReport) {
  const Product product(ProductSettings{.ops = "*/"});
  EXPECT_TRUE(std::isinf(BlockHarness(product).SetInput(0, 1.0).SetInput(1, 0.0).OutputValue(0)));
}

TEST(Product, FromParameters) {
  const auto product =
      StandardBlocks().Make("Product", {{"ops", std::string("/")}, {"width", 1.0}});
  EXPECT_EQ(BlockHarness(*product).SetInput(0, 4.0).OutputValue(0), 0.25);  // 1 / 4
}

TEST(Product, RejectsBadOperatorsAndWidths) {
  ExpectParameterError([] { Product(ProductSettings{.ops = ""}); }, "ops", "per input");
  ExpectParameterError([] { Product(ProductSettings{.ops = "*+"}); }, "ops",
                       "may hold only '*' or '/'");
  ExpectParameterError([] { Product(ProductSettings{.width = 0}); }, "width", "must be at least 1");
}

}  // namespace
}  // namespace blocksim
