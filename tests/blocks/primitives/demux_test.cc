#include "blocks/math/demux.h"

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

TEST(Demux, SplitsIntoConsecutivePieces) {
  const Demux demux(DemuxSettings{.widths = {2, 1}});
  EXPECT_EQ(demux.input_port(0).width, 3);
  ASSERT_EQ(demux.num_outputs(), 2);
  EXPECT_EQ(demux.output_port(1).name, "y2");
  EXPECT_TRUE(demux.output_port(1).feedthrough.DependsOn(0));
  BlockHarness h(demux);
  h.SetInput(0, Vec({1, 2, 3}));
  ExpectVectorNear(h.Output(0), Vec({1, 2}));
  ExpectVectorNear(h.Output(1), Vec({3}));
}

TEST(Demux, FromParameters) {
  const auto demux = StandardBlocks().Make("Demux", {{"widths", std::vector<double>{1, 1, 1}}});
  BlockHarness h(*demux);
  h.SetInput(0, Vec({4, 5, 6}));
  EXPECT_EQ(h.OutputValue(2), 6);
}

TEST(Demux, RejectsBadWidths) {
  ExpectParameterError([] { Demux(DemuxSettings{.widths = {}}); }, "widths", "at least one width");
  ExpectParameterError(
      [] {
        Demux(DemuxSettings{.widths = {2, -1}});
      },
      "widths", "widths of at least 1");
  ExpectParameterError([] { Demux(DemuxSettings{.widths = {0.5, 1}}); }, "widths", "whole numbers");
  ExpectParameterError(
      [] {
        Demux(DemuxSettings{.widths = {1, NAN}});
      },
      "widths", "must be finite in every element");
}

}  // namespace
}  // namespace blocksim
