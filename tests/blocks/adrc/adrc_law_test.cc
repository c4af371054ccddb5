#include "blocks/adrc/adrc_law.h"

#include <gtest/gtest.h>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExampleWith;
using testing::ExpectParameterError;
using testing::Vec;

double Control(const AdrcLaw& law, double u0, const Eigen::VectorXd& xhat) {
  BlockHarness h(law);
  h.SetInput("u0", u0).SetInput("xhat", xhat);
  return h.OutputValue("u");
}

// b0 = 2, u0 = 10, xhat3 = 6: printed 10 - 6 / 2 = 7; standard (10 - 6) / 2 = 2.
TEST(AdrcLaw, PrintedAndStandardForms) {
  const AdrcLaw printed(AdrcLawSettings{.b0 = 2});
  const AdrcLaw standard(AdrcLawSettings{.b0 = 2, .form = "standard"});
  EXPECT_DOUBLE_EQ(Control(printed, 10, Vec({100, 200, 6})), 7);
  EXPECT_DOUBLE_EQ(Control(standard, 10, Vec({100, 200, 6})), 2);
  EXPECT_DOUBLE_EQ(Control(printed, 10, Vec({100, 200, -6})), 13);
}

// Order 3: the disturbance estimate is the fourth element.
TEST(AdrcLaw, UsesTheLastElement) {
  const AdrcLaw law(AdrcLawSettings{.order = 3, .b0 = 4});
  EXPECT_EQ(law.input_port(law.FindInput("xhat")).width, 4);
  EXPECT_DOUBLE_EQ(Control(law, 1, Vec({9, 9, 9, 8})), 1 - 8.0 / 4);
  EXPECT_TRUE(law.output_port(0).feedthrough.DependsOn(law.FindInput("u0")));
  EXPECT_TRUE(law.output_port(0).feedthrough.DependsOn(law.FindInput("xhat")));
}

TEST(AdrcLaw, ParameterErrors) {
  ExpectParameterError([] { AdrcLaw(AdrcLawSettings{.b0 = 0}); }, "b0", "must be finite and not 0");
  ExpectParameterError([] { AdrcLaw(AdrcLawSettings{.order = 0, .b0 = 2}); }, "order",
                       "must be from 1 to 64");
  ExpectParameterError([] { AdrcLaw(AdrcLawSettings{.b0 = 2, .form = "textbook"}); }, "form",
                       "must be one of \"printed\", \"standard\"");
  ExpectParameterError(
      [] { StandardBlocks().Make("AdrcLaw", ExampleWith("AdrcLaw", "form", 1.0)); }, "form",
      "must be a text");
}

// b0 belongs to the plant the observer assumes: the law has no default for it.
TEST(AdrcLaw, B0IsRequired) {
  ExpectParameterError([] { AdrcLaw(AdrcLawSettings{}); }, "b0", "of AdrcLaw is required");
  ExpectParameterError(
      [] {
        StandardBlocks().Make("AdrcLaw", {{"order", 2.0}});
      },
      "b0", "AdrcLaw needs parameter 'b0'");
}

}  // namespace
}  // namespace blocksim
