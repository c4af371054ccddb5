// Compile once, run many: a study run equals a lone run of the diagram with the same overrides,
// bit for bit, whether its values are tuned into the shared model or need a compile of their
// own, on one thread or several; a failing run is reported and does not throw.

#include "apps/study_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "apps/prepared_diagram.h"
#include "blocks/standard_blocks.h"
#include "tests/cli/cli_fixture.h"
#include "tests/support/scratch_dir.h"

namespace blocksim {
namespace {

using Overrides = std::vector<std::pair<std::string, std::string>>;

std::string Fig4() { return test_support::SourceDir() + "/diagrams/paper/fig4_disturbance.xml"; }

// The indices of a lone run of `path` with `overrides`, loaded and compiled on its own.
std::vector<std::pair<std::string, double>> LoneRun(const std::string& path,
                                                    const Overrides& overrides) {
  LoadOptions options;
  options.overrides = overrides;
  PreparedDiagram prepared(path, StandardBlocks(), options);
  prepared.simulator().Run();
  std::vector<std::pair<std::string, double>> indices;
  for (const CompiledModel::NamedIndex& index : prepared.model().PerformanceIndices()) {
    indices.emplace_back(index.name, prepared.simulator().SignalValue(index.slot));
  }
  return indices;
}

// A unit step through the lag 1/(s + 1): y = 1 - e^-t, and the ISE over [0, 1] is
// int_0^1 e^(-2t) dt = (1 - e^-2) / 2. The transfer function's denominator is tunable, but a
// longer one adds states: a change of shape.
constexpr char kLag[] = R"(<diagram name="lag">
  <simulation solver="rk4" stop="1" step="1e-3"/>
  <blocks>
    <block name="u" type="Step" time="0" before="0" after="1"/>
    <block name="plant" type="TransferFunction" numerator="1" denominator="1 1"/>
    <block name="ise" type="Ise"/>
  </blocks>
  <connections>
    <connect from="u.y" to="plant.u"/>
    <connect from="u.y" to="ise.r"/>
    <connect from="plant.y" to="ise.y"/>
  </connections>
</diagram>)";

TEST(StudyRunner, ABaseRunEqualsALoneRun) {
  const DiagramSource source = DiagramSource::Read(Fig4());
  const StudyRunner runner(source, StandardBlocks(), {});
  const StudyRunResult run = runner.Run({});
  ASSERT_TRUE(run.ok()) << run.error;
  EXPECT_FALSE(run.recompiled);
  EXPECT_EQ(run.indices, LoneRun(Fig4(), {}));
  EXPECT_EQ(run.end_time, 10);
}

TEST(StudyRunner, TunedValuesEqualALoneRunWithThoseOverrides) {
  const DiagramSource source = DiagramSource::Read(Fig4());
  const StudyRunner runner(source, StandardBlocks(), {});
  // A diagram parameter evaluated into several blocks, and one block parameter inside a model.
  const Overrides overrides = {{"omega0", "50"}, {"leso_drive/motor.J", "0.3"}};
  const StudyRunResult run = runner.Run(overrides);
  ASSERT_TRUE(run.ok()) << run.error;
  EXPECT_FALSE(run.recompiled);  // tunable: the shared compiled model served the run
  EXPECT_EQ(run.indices, LoneRun(Fig4(), overrides));
  EXPECT_NE(run.indices, LoneRun(Fig4(), {}));
}

TEST(StudyRunner, AStructuralChangeGetsItsOwnCompile) {
  test_support::ScratchDir dir;
  const std::string path = dir.Write("lag.xml", kLag);
  const DiagramSource source = DiagramSource::Read(path);
  const StudyRunner runner(source, StandardBlocks(), {});
  const StudyRunResult base = runner.Run({});
  ASSERT_TRUE(base.ok()) << base.error;
  EXPECT_NEAR(base.indices.at(0).second, (1 - std::exp(-2.0)) / 2, 1e-9);
  const Overrides second_order = {{"plant.denominator", "1 3 2"}};  // 1 / ((s + 1)(s + 2))
  const StudyRunResult run = runner.Run(second_order);
  ASSERT_TRUE(run.ok()) << run.error;
  EXPECT_TRUE(run.recompiled);
  EXPECT_EQ(run.indices, LoneRun(path, second_order));
  EXPECT_GT(run.indices.at(0).second, base.indices.at(0).second);  // slower: a larger error
}

TEST(StudyRunner, RunsOnTwoThreadsEqualRunsOnOne) {
  const DiagramSource source = DiagramSource::Read(Fig4());
  const StudyRunner runner(source, StandardBlocks(), {});
  const Overrides slow = {{"omega0", "20"}}, fast = {{"omega0", "60"}};
  const StudyRunResult slow_alone = runner.Run(slow), fast_alone = runner.Run(fast);
  StudyRunResult slow_threaded, fast_threaded;
  std::thread a([&] { slow_threaded = runner.Run(slow); });
  std::thread b([&] { fast_threaded = runner.Run(fast); });
  a.join();
  b.join();
  EXPECT_EQ(slow_threaded.indices, slow_alone.indices);
  EXPECT_EQ(fast_threaded.indices, fast_alone.indices);
  EXPECT_NE(slow_alone.indices, fast_alone.indices);
}

TEST(StudyRunner, AFailingRunIsReportedNotThrown) {
  const DiagramSource source = DiagramSource::Read(Fig4());
  const StudyRunner runner(source, StandardBlocks(), {});
  const StudyRunResult bad_value = runner.Run({{"omega0", "-1"}});
  EXPECT_FALSE(bad_value.ok());
  EXPECT_NE(bad_value.error.find("w0"), std::string::npos) << bad_value.error;
  const StudyRunResult unknown = runner.Run({{"nothing", "1"}});
  EXPECT_NE(unknown.error.find("has no parameter 'nothing'"), std::string::npos) << unknown.error;
  EXPECT_TRUE(runner.Run({}).ok());  // the runner is unharmed
}

}  // namespace
}  // namespace blocksim
