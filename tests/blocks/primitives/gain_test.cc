#include "blocks/math/gain.h"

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

TEST(Gain, ScalesEveryElement) {
  const Gain gain(GainSettings{.k = 2.5, .width = 3});
  EXPECT_TRUE(gain.output_port(0).feedthrough.DependsOn(0));
  BlockHarness h(gain);
  // 2.5 * [1, -2, 0.4] = [2.5, -5, 1]
  ExpectVectorNear(h.SetInput(0, Vec({1, -2, 0.4})).Output(0), Vec({2.5, -5, 1}));
}

TEST(Gain, FromParameters) {
  const auto gain = StandardBlocks().Make("Gain", {{"k", -3.0}, {"width", 1.0}});
  EXPECT_EQ(dynamic_cast<const Gain&>(*gain).k(), -3);
  EXPECT_EQ(BlockHarness(*gain).SetInput(0, 2.0).OutputValue(0), -6);
}

TEST(Gain, RejectsAWidthBelowOne) {
  ExpectParameterError([] { Gain(GainSettings{.width = 0}); }, "width", "must be at least 1");
}

TEST(Gain, RejectsAGainThatIsNotFinite) {
  ExpectParameterError([] { Gain(GainSettings{.k = NAN}); }, "k", "must be finite, got nan");
  ExpectParameterError([] { Gain(GainSettings{.k = -INFINITY}); }, "k", "must be finite, got -inf");
  // From a diagram as from C++.
  ExpectParameterError(
      [] {
        StandardBlocks().Make("Gain", {{"k", INFINITY}});
      },
      "k", "must be finite, got inf");
}

}  // namespace
}  // namespace blocksim
