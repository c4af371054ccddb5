// `validate` checks what `run` will before simulating: a diagram that validates does not fail
// after its run for a reason its file already held, and `run` reports such a reason before
// writing anything.

#include <gtest/gtest.h>

#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

// x' = 2 over 1 s with one figure of the <figure> attributes `figure`.
std::string WithFigure(const std::string& name, const std::string& figure) {
  return R"(<diagram name=")" + name + R"(">
  <simulation solver="rk4" stop="1" step="0.01"/>
  <blocks>
    <block name="source" type="Constant" value="2"/>
    <block name="integral" type="Integrator"/>
  </blocks>
  <connections><connect from="source.y" to="integral.u"/></connections>
  <log><signal port="integral.y" as="x"/></log>
  <figure file="x.png" )" +
         figure + R"(>
    <axes title="the speed" xlabel="t [s]" ylabel="rad/s"><line signal="x"/></axes>
  </figure>
</diagram>
)";
}

class ValidateTest : public ::testing::Test {
 protected:
  std::string Out() const { return dir_.path() + "/out"; }
  // Expects validate and run to fail with `message` at `diagram` and run to write nothing.
  void ExpectRefusedBeforeRunning(const std::string& diagram, const std::string& message) {
    const CliResult validate = Cli({"validate", diagram});
    EXPECT_EQ(validate.code, kExitFailure);
    EXPECT_EQ(validate.out, "");
    EXPECT_NE(validate.err.find(message), std::string::npos) << validate.err;
    const CliResult run = Cli({"run", diagram, "-o", Out()});
    EXPECT_EQ(run.code, kExitFailure);
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(Out()));
  }
  test_support::ScratchDir dir_;
};

TEST_F(ValidateTest, AFigureBelowTheRenderersSmallestSize) {
  const std::string diagram = dir_.Write("d.xml", WithFigure("small", R"(width="10")"));
  ExpectRefusedBeforeRunning(
      diagram, diagram +
                   ":9:3: error: attribute 'width' of <figure> must be a whole number of at "
                   "least 16, got '10'");
}

TEST_F(ValidateTest, AFigureTooSmallForItsTitlesAndLabels) {
  // 120 x 80 px leaves no room for a 16 px title, the axes' title, labels and ticks.
  const std::string diagram = dir_.Write(
      "d.xml", WithFigure("cramped", R"(width="120" height="80" title="Figure 1: the speed")"));
  ExpectRefusedBeforeRunning(diagram, diagram +
                                          ":9:3: error: figure 120x80 px is too small for its axes "
                                          "and their labels");
  // Without figures the run has nothing to draw, so nothing to refuse.
  EXPECT_EQ(Cli({"run", diagram, "-o", Out(), "-q", "--no-figures"}).code, kExitOk);
}

TEST_F(ValidateTest, TwoDiagramsOfOneName) {
  const std::string a = dir_.Write("a.xml", WithFigure("same", ""));
  const std::string b = dir_.Write("b.xml", WithFigure("same", ""));
  const CliResult validate = Cli({"validate", a, b});
  EXPECT_EQ(validate.code, kExitFailure);
  EXPECT_EQ(validate.out, a + ": ok\n");
  EXPECT_EQ(validate.err, b + ": error: another diagram of this command is also named 'same'; "
                              "their outputs would overwrite each other\n");
}

}  // namespace
}  // namespace blocksim
