#include "blocks/math/mux.h"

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

TEST(Mux, StacksInputsInOrder) {
  const Mux mux(MuxSettings{.widths = {1, 2}});
  ASSERT_EQ(mux.num_inputs(), 2);
  EXPECT_EQ(mux.input_port(1).name, "u2");
  EXPECT_EQ(mux.input_port(1).width, 2);
  EXPECT_EQ(mux.output_port(0).width, 3);
  BlockHarness h(mux);
  ExpectVectorNear(h.SetInput(0, 5.0).SetInput(1, Vec({6, 7})).Output(0), Vec({5, 6, 7}));
}

TEST(Mux, FromParameters) {
  const auto mux = StandardBlocks().Make("Mux", {{"widths", std::vector<double>{2, 1}}});
  BlockHarness h(*mux);
  ExpectVectorNear(h.SetInput(0, Vec({1, 2})).SetInput(1, 3.0).Output(0), Vec({1, 2, 3}));
}

TEST(Mux, RejectsBadWidths) {
  ExpectParameterError([] { Mux(MuxSettings{.widths = {}}); }, "widths", "at least one width");
  ExpectParameterError(
      [] {
        Mux(MuxSettings{.widths = {1, 0}});
      },
      "widths", "widths of at least 1");
  ExpectParameterError([] { Mux(MuxSettings{.widths = {1.5}}); }, "widths", "whole numbers");
  ExpectParameterError([] { Mux(MuxSettings{.widths = {INFINITY}}); }, "widths",
                       "must be finite in every element");
}

}  // namespace
}  // namespace blocksim
