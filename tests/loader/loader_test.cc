// What a well-formed diagram loads into: parameters, overrides, block parameters of every kind,
// connections, simulation settings, logs and figures.

#include <gtest/gtest.h>

#include "tests/loader/loader_test_util.h"
#include "tests/loader/test_blocks.h"

namespace blocksim::loader_test {
namespace {

const BlockInstance& Instance(const LoadedDiagram& loaded, const std::string& full_name) {
  for (const BlockInstance& instance : loaded.blocks) {
    if (instance.full_name == full_name) return instance;
  }
  throw std::runtime_error("no block " + full_name);
}

const char* const kDiagram = R"(<diagram name="motor_speed">
  <parameters>
    <parameter name="omega0" value="35" unit="rad/s"/>
    <parameter name="beta1" value="3*omega0"/>
    <parameter name="T_end" value="10"/>
  </parameters>
  <simulation solver="dopri5" start="0.5" stop="T_end" step="1e-5" rtol="1e-7" atol="1e-9"
              max-step="0.01" output-step="1e-3" event-tolerance="1e-12"/>
  <blocks>
    <block name="g"    type="Gain" k="beta1 - 5"/>
    <block name="p"    type="Polynomial" c="3*omega0 3*omega0^2 omega0^3"/>
    <block name="s"    type="Sum" signs="+-"/>
    <block name="i"    type="Integrator"/>
    <block name="fan"  type="Repeat" n="2+3"/>
  </blocks>
  <connections>
    <connect from="i.y" to="g.u"/>
    <connect from="g.y" to="s.u1"/>
    <connect from="i.y" to="s.u2"/>
    <connect from="s.y" to="i.u"/>
    <connect from="i.y" to="p.u"/>
    <connect from="i.y" to="fan.u"/>
  </connections>
  <log>
    <signal port="i.y" as="x"/>
    <signal port="fan.y" element="4"/>
  </log>
</diagram>)";

TEST(LoaderTest, EvaluatesParametersInOrder) {
  test_support::ScratchDir files;
  const LoadedDiagram loaded = Load(files.Write("d.xml", kDiagram)).loaded;
  EXPECT_EQ(loaded.name, "motor_speed");
  ASSERT_EQ(loaded.parameters.size(), 3u);
  EXPECT_EQ(loaded.parameters[0].name, "omega0");
  EXPECT_EQ(loaded.parameters[0].value, 35);
  EXPECT_EQ(loaded.parameters[0].unit, "rad/s");
  EXPECT_EQ(loaded.parameters[1].value, 105);
  EXPECT_EQ(loaded.parameters[1].expression, "3*omega0");
  EXPECT_EQ(loaded.parameters[1].origin.where, files.path() + "/d.xml:4:5");
}

TEST(LoaderTest, ConvertsBlockParametersByTheirDeclaredKind) {
  test_support::ScratchDir files;
  const LoadedDiagram loaded = Load(files.Write("d.xml", kDiagram)).loaded;
  EXPECT_EQ(Instance(loaded, "g").parameters.GetNumber("k"), 100);  // "a - b" is one number
  EXPECT_EQ(Instance(loaded, "p").parameters.GetVector("c"),
            (std::vector<double>{105, 3675, 42875}));
  EXPECT_EQ(Instance(loaded, "s").parameters.GetText("signs"), "+-");  // literal, not evaluated
  EXPECT_EQ(Instance(loaded, "fan").parameters.GetInteger("n"), 5);
  EXPECT_EQ(Instance(loaded, "i").parameters.GetNumber("x0"), 0);  // the type's default
  EXPECT_EQ(Instance(loaded, "i").type, "Integrator");
  EXPECT_EQ(Instance(loaded, "p").origin.where, files.path() + "/d.xml:11:5");
  // The blocks are built from those values.
  const LoadedFile file = Load(files.Write("d.xml", kDiagram));
  const Diagram::BlockEntry& gain = file.diagram.blocks()[0];
  EXPECT_EQ(gain.name, "g");
  EXPECT_EQ(dynamic_cast<const TestGain&>(*gain.block).k(), 100);
  EXPECT_EQ(gain.origin.where, files.path() + "/d.xml:10:5");
}

TEST(LoaderTest, KeepsConnectionsWithTheirOrigins) {
  test_support::ScratchDir files;
  const LoadedFile file = Load(files.Write("d.xml", kDiagram));
  const auto& connections = file.diagram.connections();
  ASSERT_EQ(connections.size(), 6u);
  EXPECT_EQ(connections[1].from, "g.y");
  EXPECT_EQ(connections[1].to, "s.u1");
  EXPECT_EQ(connections[1].origin.where, files.path() + "/d.xml:18:5");
}

TEST(LoaderTest, MapsSimulationSettings) {
  test_support::ScratchDir files;
  const SimulatorConfig config = Load(files.Write("d.xml", kDiagram)).loaded.config;
  EXPECT_EQ(config.solver, "dopri5");
  EXPECT_EQ(config.start, 0.5);
  EXPECT_EQ(config.stop, 10);
  EXPECT_EQ(config.step, 1e-5);
  EXPECT_EQ(config.rtol, 1e-7);
  EXPECT_EQ(config.atol, 1e-9);
  EXPECT_EQ(config.max_step, 0.01);
  EXPECT_EQ(config.output_step, 1e-3);
  EXPECT_EQ(config.event_tolerance, 1e-12);
}

TEST(LoaderTest, SimulationDefaultsWithoutTheElement) {
  test_support::ScratchDir files;
  const LoadedDiagram loaded = Load(files.Write("d.xml", "<diagram/>")).loaded;
  const SimulatorConfig defaults;
  EXPECT_EQ(loaded.config.solver, defaults.solver);
  EXPECT_EQ(loaded.config.stop, defaults.stop);
  EXPECT_EQ(loaded.config.step, defaults.step);
  EXPECT_EQ(loaded.name, "d");  // a diagram without a name is named after its file
}

TEST(LoaderTest, CollectsLogRequests) {
  test_support::ScratchDir files;
  const LoadedDiagram loaded = Load(files.Write("d.xml", kDiagram)).loaded;
  ASSERT_EQ(loaded.logs.size(), 2u);
  EXPECT_EQ(loaded.logs[0].port, "i.y");
  EXPECT_EQ(loaded.logs[0].element, -1);
  EXPECT_EQ(loaded.logs[0].name, "x");
  EXPECT_EQ(loaded.logs[1].element, 4);
  EXPECT_EQ(loaded.logs[1].name, "fan.y");  // without `as`, the signal is named by its port
  ASSERT_EQ(loaded.log_origins.size(), 2u);
  EXPECT_EQ(loaded.log_origins[1].where, files.path() + "/d.xml:26:5");
}

TEST(LoaderTest, OverridesReplaceParametersBeforeEvaluation) {
  test_support::ScratchDir files;
  LoadOptions options;
  options.overrides = {{"omega0", "50"}, {"T_end", "beta1/10"}};
  const LoadedDiagram loaded = Load(files.Write("d.xml", kDiagram), options).loaded;
  EXPECT_EQ(loaded.parameters[0].value, 50);
  EXPECT_EQ(loaded.parameters[0].expression, "50");
  EXPECT_EQ(loaded.parameters[1].value, 150);  // beta1 = 3*omega0 sees the new omega0
  EXPECT_EQ(loaded.config.stop, 15);           // an override may use earlier parameters
  EXPECT_EQ(Instance(loaded, "g").parameters.GetNumber("k"), 145);
}

TEST(LoaderTest, LastOverrideOfANameWins) {
  test_support::ScratchDir files;
  LoadOptions options;
  options.overrides = {{"omega0", "50"}, {"omega0", "40"}};
  EXPECT_EQ(Load(files.Write("d.xml", kDiagram), options).loaded.parameters[0].value, 40);
}

}  // namespace
}  // namespace blocksim::loader_test
