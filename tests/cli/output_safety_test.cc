// `blocksim run` writes only below -o, only files it creates itself, and deletes nothing it did
// not create: names that would escape are refused before anything is written, a planted
// symbolic link is not written through, a failed write says why, and a full disk ends in an
// error that metrics.json records.

#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

#include "apps/folder_lock.h"
#include "core/base/atomic_file.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

// ramp_integral.xml (tests/cli/data) with another name, figure file or log name.
std::string Ramp(const std::string& name, const std::string& figure_file,
                 const std::string& log_name = "x") {
  return R"(<diagram name=")" + name + R"(">
  <simulation solver="rk4" stop="1" step="0.01"/>
  <blocks>
    <block name="source" type="Constant" value="2"/>
    <block name="integral" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="source.y" to="integral.u"/>
  </connections>
  <log>
    <signal port="integral.y" as=")" +
         log_name + R"("/>
  </log>
  <figure file=")" +
         figure_file + R"(">
    <axes><line signal=")" +
         log_name + R"("/></axes>
  </figure>
</diagram>
)";
}

class OutputSafetyTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& relative) const { return dir_.path() + "/" + relative; }
  CliResult Run(const std::string& diagram) const {
    return Cli({"run", diagram, "-o", Path("work/out"), "-q"});
  }
  test_support::ScratchDir dir_;
};

TEST_F(OutputSafetyTest, ADiagramNameThatClimbsOutWritesNothing) {
  const std::string diagram = dir_.Write("work/d.xml", Ramp("../../x/y", "x.png"));
  const CliResult result = Run(diagram);
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(diagram + ":1:1: error: attribute 'name' of <diagram> '../../x/y'"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(FilesUnder(dir_.path()), (std::vector<std::string>{"work/d.xml"}));
  EXPECT_EQ(Cli({"validate", diagram}).code, kExitFailure);  // validate finds it too
}

TEST_F(OutputSafetyTest, AFigureFileOutsideTheFolderIsRefusedAndNothingIsOverwritten) {
  const std::string victim = dir_.Write("work/out/p.png", "not yours");
  for (const std::string& file : {std::string("../p.png"), victim}) {
    const std::string diagram = dir_.Write("work/d.xml", Ramp("ramp", file));
    const CliResult result = Run(diagram);
    EXPECT_EQ(result.code, kExitFailure) << file;
    EXPECT_NE(result.err.find(diagram + ":13:3: error: attribute 'file' of <figure>"),
              std::string::npos)
        << result.err;
    EXPECT_EQ(test_support::ReadFile(victim), "not yours");
    EXPECT_FALSE(std::filesystem::exists(Path("work/out/ramp")));
    EXPECT_EQ(Cli({"validate", diagram}).code, kExitFailure);
  }
}

TEST_F(OutputSafetyTest, ALogNameThatWouldSplitTheCsvIsRefused) {
  const std::string diagram = dir_.Write("work/d.xml", Ramp("ramp", "x.png", "a,b"));
  const CliResult result = Run(diagram);
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(diagram + ":11:5: error: attribute 'as' of <signal> 'a,b'"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(Path("work/out")));
}

TEST_F(OutputSafetyTest, ARunThatFailsBeforeSimulatingLeavesItsFolderAsItFoundIt) {
  ASSERT_EQ(Run(dir_.Write("work/d.xml", Ramp("ramp", "x.png"))).code, kExitOk);
  const std::vector<std::string> files = FilesUnder(Path("work/out/ramp"));
  ASSERT_EQ(files, (std::vector<std::string>{"metrics.json", "signals.csv", "x.png"}));
  std::vector<std::string> before;
  for (const std::string& file : files)
    before.push_back(test_support::ReadFile(Path("work/out/ramp/" + file)));

  std::string broken = Ramp("ramp", "x.png");
  broken.replace(broken.find("Integrator"), 10, "Integrater");
  const CliResult result = Run(dir_.Write("work/d.xml", broken));
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find("Integrater"), std::string::npos) << result.err;
  EXPECT_EQ(FilesUnder(Path("work/out/ramp")), files);
  for (size_t i = 0; i < files.size(); ++i) {
    EXPECT_TRUE(test_support::ReadFile(Path("work/out/ramp/" + files[i])) == before[i]) << files[i];
  }
}

TEST_F(OutputSafetyTest, APlantedSymlinkAtTheTemporaryNameIsNotWrittenThrough) {
  const std::string victim = dir_.Write("victim.txt", "precious");
  const std::string csv = Path("work/out/ramp/signals.csv");
  std::filesystem::create_directories(Path("work/out/ramp"));
  std::filesystem::create_symlink(victim, TemporaryPath(csv, 0));
  ASSERT_EQ(Run(dir_.Write("work/d.xml", Ramp("ramp", "x.png"))).code, kExitOk);
  EXPECT_EQ(test_support::ReadFile(victim), "precious");
  EXPECT_TRUE(std::filesystem::is_symlink(TemporaryPath(csv, 0)));  // not this run's to remove
  EXPECT_EQ(test_support::ReadFile(csv).rfind("time,x\n0,0\n", 0), 0u);
  EXPECT_FALSE(std::filesystem::exists(TemporaryPath(csv, 1)));  // the one it used is renamed
}

TEST_F(OutputSafetyTest, AFolderLockedByAnotherRunIsRefused) {
  std::filesystem::create_directories(Path("work/out/ramp"));
  const FolderLock other(Path("work/out/ramp"));
  const CliResult result = Run(dir_.Write("work/d.xml", Ramp("ramp", "x.png")));
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(Path("work/out/ramp") +
                            ": error: another blocksim run is writing into this folder"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(FilesUnder(Path("work/out/ramp")),
            (std::vector<std::string>{FolderLock::kFileName}));  // the other run's lock only
}

TEST_F(OutputSafetyTest, ControlCharactersInMessagesAreEscaped) {
  const CliResult command = Cli({"r\x1b[2Jun"});
  EXPECT_EQ(command.code, kExitUsage);
  EXPECT_NE(command.err.find("unknown command 'r\\x1b[2Jun'"), std::string::npos) << command.err;
  const std::string csv = dir_.Write("data.csv", "time,\x1b[31mred\n0,1\n");
  const CliResult plot = Cli({"plot", csv, "--y", "blue", "-o", Path("p.png")});
  EXPECT_EQ(plot.code, kExitFailure);
  EXPECT_NE(plot.err.find("\\x1b[31mred"), std::string::npos) << plot.err;
  EXPECT_EQ(plot.err.find('\x1b'), std::string::npos);
}

// A tmpfs of 16 KiB: room for signals.csv and metrics.json (a page each), not for a large PNG.
class FullDiskTest : public OutputSafetyTest {
 protected:
  void SetUp() override {
    disk_ = Path("disk");
    std::filesystem::create_directories(disk_);
    if (mount("tmpfs", disk_.c_str(), "tmpfs", 0, "size=16k") != 0) {
      GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno)
                   << "); the full-disk case needs root or CAP_SYS_ADMIN";
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) umount2(disk_.c_str(), MNT_DETACH);
  }
  std::string disk_;
  bool mounted_ = false;
};

TEST_F(FullDiskTest, APngThatDoesNotFitIsAnErrorThatSaysWhyAndNamesTheFile) {
  std::string diagram = Ramp("ramp", "x.png");
  diagram.replace(diagram.find("<figure file=\"x.png\""), 20,
                  "<figure file=\"x.png\" width=\"4000\" height=\"3000\" title=\"big\"");
  const CliResult result = Cli({"run", dir_.Write("d.xml", diagram), "-o", disk_ + "/out", "-q"});
  EXPECT_EQ(result.code, kExitFailure);
  const std::string png = disk_ + "/out/ramp/x.png";
  EXPECT_NE(result.err.find(png + ": error: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("No space left on device"), std::string::npos) << result.err;
  EXPECT_EQ(FilesUnder(disk_ + "/out/ramp"),
            (std::vector<std::string>{"metrics.json", "signals.csv"}));  // no temporary file
  const auto metrics =
      nlohmann::json::parse(test_support::ReadFile(disk_ + "/out/ramp/metrics.json"));
  EXPECT_EQ(metrics["status"], "error");
  EXPECT_NE(metrics["error"].get<std::string>().find("No space left on device"), std::string::npos);
  EXPECT_EQ(metrics["kept"], nlohmann::json({"signals.csv", "metrics.json"}));
}

}  // namespace
}  // namespace blocksim
