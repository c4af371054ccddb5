// The blocksim executable itself: exit codes as a shell sees them, and what goes to stdout and
// stderr when they are not terminals.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include "apps/block_docs.h"
#include "blocks/standard_blocks.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class BinaryTest : public ::testing::Test {
 protected:
  // Runs the executable with stdout and stderr redirected to files (so neither is a terminal).
  CliResult Exec(const std::vector<std::string>& args) {
    std::string command = std::string("'") + BLOCKSIM_EXE + "'";
    for (const std::string& arg : args) command += " '" + arg + "'";
    const std::string out = dir_.path() + "/stdout", err = dir_.path() + "/stderr";
    const int status = std::system((command + " >'" + out + "' 2>'" + err + "'").c_str());
    EXPECT_TRUE(WIFEXITED(status)) << command;
    return {WEXITSTATUS(status), test_support::ReadFile(out), test_support::ReadFile(err)};
  }
  test_support::ScratchDir dir_;
};

TEST_F(BinaryTest, ExitCodes) {
  EXPECT_EQ(Exec({"--help"}).code, 0);
  EXPECT_EQ(Exec({"run", "--no-such-option", DataFile("ramp_integral.xml")}).code, 2);
  EXPECT_EQ(Exec({"validate", dir_.path() + "/missing.xml"}).code, 1);
  EXPECT_EQ(Exec({"validate", DataFile("malformed.xml")}).code, 1);
  EXPECT_EQ(Exec({"validate", DataFile("ramp_integral.xml")}).code, 0);
}

TEST_F(BinaryTest, ARunPrintsItsSummaryOnStdoutAndNothingOnStderr) {
  const CliResult result = Exec({"run", DataFile("ramp_integral.xml"), "-o", dir_.path() + "/o"});
  EXPECT_EQ(result.code, 0);
  EXPECT_EQ(result.out.rfind("ramp_integral: ", 0), 0u) << result.out;
  EXPECT_EQ(result.err, "");  // no progress bar when stderr is not a terminal
}

TEST_F(BinaryTest, ErrorsGoToStderrOnly) {
  const CliResult result = Exec({"run", DataFile("unknown_block.xml"), "-o", dir_.path() + "/o"});
  EXPECT_EQ(result.code, 1);
  EXPECT_EQ(result.out, "");
  EXPECT_NE(result.err.find("unknown_block.xml:6:"), std::string::npos) << result.err;
}

TEST_F(BinaryTest, MarkdownIsTheBlockReference) {
  const CliResult result = Exec({"blocks", "--markdown"});
  EXPECT_EQ(result.code, 0);
  EXPECT_TRUE(result.out == BlocksMarkdown(StandardBlocks()));
}

}  // namespace
}  // namespace blocksim
