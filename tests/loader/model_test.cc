// Models: instantiation as subsystems, parameters and overrides, nesting, paths relative to
// the file that names a model, and models that include themselves.

#include <gtest/gtest.h>

#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

const BlockInstance* FindInstance(const LoadedDiagram& loaded, const std::string& full_name) {
  for (const BlockInstance& instance : loaded.blocks) {
    if (instance.full_name == full_name) return &instance;
  }
  return nullptr;
}

double Number(const LoadedDiagram& loaded, const std::string& full_name,
              const std::string& parameter) {
  const BlockInstance* instance = FindInstance(loaded, full_name);
  if (!instance) throw std::runtime_error("no block " + full_name);
  return instance->parameters.GetNumber(parameter);
}

const Diagram& Subsystem(const Diagram& diagram, const std::string& name) {
  for (const Diagram::BlockEntry& entry : diagram.blocks()) {
    if (entry.name == name && entry.subsystem) return *entry.subsystem;
  }
  throw std::runtime_error("no subsystem " + name);
}

const std::string kModelPath = "tests/loader/data/models/first_order.xml";
const std::string kDiagramPath = "tests/loader/data/diagrams/cascade_step.xml";

TEST(ModelTest, ModelBlocksBecomeNestedSubsystems) {
  const LoadedDiagram loaded = Load(test_support::SourceDir() + "/" + kDiagramPath).loaded;
  std::vector<std::string> names;
  for (const BlockInstance& instance : loaded.blocks) names.push_back(instance.full_name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "src", "plant/stage1/in", "plant/stage1/fb", "plant/stage1/err",
                       "plant/stage1/x", "plant/stage2/in", "plant/stage2/fb", "plant/stage2/err",
                       "plant/stage2/x", "shape", "fan"}));
  const LoadedFile file = Load(test_support::SourceDir() + "/" + kDiagramPath);
  const Diagram& plant = Subsystem(file.diagram, "plant");
  EXPECT_EQ(plant.name(), "cascade");
  const Diagram& stage2 = Subsystem(plant, "stage2");
  EXPECT_EQ(stage2.name(), "first_order");
  ASSERT_EQ(stage2.inports().size(), 1u);
  EXPECT_EQ(stage2.inports()[0].name, "r");
  ASSERT_EQ(stage2.outports().size(), 1u);
  EXPECT_EQ(stage2.outports()[0].name, "y");
  // Bare names inside a model are the model's own ports.
  EXPECT_EQ(stage2.connections().front().from, "r");
  EXPECT_EQ(stage2.connections().back().to, "y");
}

TEST(ModelTest, ParametersFlowThroughOverridesAndDefaults) {
  const LoadedDiagram loaded = Load(test_support::SourceDir() + "/" + kDiagramPath).loaded;
  // tau1 = tau = 0.5 (override, evaluated in the diagram); tau2 = tau1/2 = 0.25 (default,
  // evaluated in the model); stage1 keeps k = 1, stage2 gets k = 2.
  EXPECT_EQ(Number(loaded, "plant/stage1/in", "k"), 1 / 0.5);
  EXPECT_EQ(Number(loaded, "plant/stage1/fb", "k"), 1 / 0.5);
  EXPECT_EQ(Number(loaded, "plant/stage2/in", "k"), 2 / 0.25);
  EXPECT_EQ(Number(loaded, "plant/stage2/fb", "k"), 1 / 0.25);
  // The origin of a block inside a model is in the model's file.
  EXPECT_EQ(FindInstance(loaded, "plant/stage2/x")->origin.where,
            test_support::SourceDir() + "/" + kModelPath + ":16:5");
}

TEST(ModelTest, OverridesAreEvaluatedInTheInstantiatingFile) {
  test_support::ScratchDir files;
  files.Write("m.xml", R"(<model>
  <parameters>
    <parameter name="a" value="1"/>
    <parameter name="b" value="2*a"/>
  </parameters>
  <blocks>
    <block name="g" type="Gain" k="b"/>
  </blocks>
</model>)");
  const std::string diagram = files.Write("d.xml", R"(<diagram>
  <parameters>
    <parameter name="x" value="4"/>
  </parameters>
  <blocks>
    <block name="m1" type="model" src="m.xml" a="x+1"/>
    <block name="m2" type="model" src="m.xml" b="x"/>
    <block name="m3" type="model" src="m.xml"/>
  </blocks>
</diagram>)");
  const LoadedDiagram loaded = Load(diagram).loaded;
  EXPECT_EQ(Number(loaded, "m1/g", "k"), 2 * (4 + 1));  // b's default sees the override of a
  EXPECT_EQ(Number(loaded, "m2/g", "k"), 4);
  EXPECT_EQ(Number(loaded, "m3/g", "k"), 2);
  // The model's own names are not visible where the override is written.
  files.Write("d.xml", R"(<diagram>
  <blocks>
    <block name="m1" type="model" src="m.xml" b="a"/>
  </blocks>
</diagram>)");
  EXPECT_TRUE(test_support::FailsAt([&] { Load(diagram); }, diagram + ":3:5",
                                    {"block 'm1': parameter 'b': undefined name 'a'"}));
}

TEST(ModelTest, UnknownOverrideIsAnError) {
  test_support::ScratchDir files;
  const std::string model = files.Write("m.xml", R"(<model name="lag">
  <parameters>
    <parameter name="tau"/>
  </parameters>
</model>)");
  const std::string diagram = files.Write("d.xml", R"(<diagram>
  <blocks>
    <block name="m" type="model" src="m.xml" tau="1" gain="2"/>
  </blocks>
</diagram>)");
  EXPECT_TRUE(test_support::FailsAt([&] { Load(diagram); }, diagram + ":3:5",
                                    {"block 'm': model 'lag' (" + model +
                                     ") has no parameter 'gain' (its "
                                     "parameters: tau)"}));
}

TEST(ModelTest, ParameterWithoutDefaultMustBeGiven) {
  test_support::ScratchDir files;
  const std::string model = files.Write("m.xml", R"(<model name="lag">
  <parameters>
    <parameter name="tau"/>
  </parameters>
</model>)");
  const std::string diagram = files.Write("d.xml", R"(<diagram>
  <blocks>
    <block name="m" type="model" src="m.xml"/>
  </blocks>
</diagram>)");
  EXPECT_TRUE(test_support::FailsAt(
      [&] { Load(diagram); }, diagram + ":3:5",
      {"block 'm': model 'lag' needs parameter 'tau' (declared at " + model + ":3:5)"}));
}

TEST(ModelTest, ErrorsInsideAModelPointIntoTheModelFile) {
  test_support::ScratchDir files;
  const std::string model = files.Write("sub/m.xml", R"(<model>
  <blocks>
    <block name="g" type="Gain" k="1/0"/>
  </blocks>
</model>)");
  const std::string diagram =
      files.Write("d.xml",
                  "<diagram>\n <blocks>\n  <block name=\"outer\" type=\"model\" "
                  "src=\"sub/m.xml\"/>\n </blocks>\n</diagram>");
  EXPECT_TRUE(test_support::FailsAt([&] { Load(diagram); }, model + ":3:5",
                                    {"block 'outer/g': parameter 'k': '1/0' is not finite"}));
}

TEST(ModelTest, PathsAreRelativeToTheFileThatNamesTheModel) {
  test_support::ScratchDir files;
  files.Write("lib/inner/leaf.xml", R"(<model><blocks>
    <block name="g" type="Gain" k="3"/>
  </blocks></model>)");
  files.Write("lib/mid.xml", R"(<model><blocks>
    <block name="leaf" type="model" src="inner/leaf.xml"/>
  </blocks></model>)");
  const std::string diagram = files.Write("runs/d.xml", R"(<diagram><blocks>
    <block name="mid" type="model" src="../lib/mid.xml"/>
  </blocks></diagram>)");
  const LoadedDiagram loaded = Load(diagram).loaded;
  ASSERT_EQ(loaded.blocks.size(), 1u);
  EXPECT_EQ(loaded.blocks[0].full_name, "mid/leaf/g");
  EXPECT_EQ(loaded.blocks[0].origin.where, files.path() + "/lib/inner/leaf.xml:2:5");
}

TEST(ModelTest, MissingModelFile) {
  test_support::ScratchDir files;
  const std::string diagram = files.Write("runs/d.xml", R"(<diagram>
  <blocks>
    <block name="ctrl" type="model" src="../models/nope.xml"/>
  </blocks>
</diagram>)");
  EXPECT_TRUE(test_support::FailsAt(
      [&] { Load(diagram); }, diagram + ":3:5",
      {"block 'ctrl': model file '../models/nope.xml' not found (looked for '" + files.path() +
       "/models/nope.xml')"}));
}

TEST(ModelTest, ModelBlockNeedsSrcAndOnlyModelBlocksHaveOne) {
  test_support::ScratchDir files;
  const std::string diagram =
      files.Write("d.xml",
                  "<diagram>\n  <blocks>\n    <block name=\"m\" type=\"model\"/>\n"
                  "  </blocks>\n</diagram>");
  EXPECT_TRUE(test_support::FailsAt([&] { Load(diagram); }, diagram + ":3:5",
                                    {"block 'm': a type=\"model\" block needs attribute 'src'"}));
  files.Write("d.xml",
              "<diagram>\n  <blocks>\n    <block name=\"g\" type=\"Gain\" src=\"m.xml\"/>"
              "\n  </blocks>\n</diagram>");
  EXPECT_TRUE(
      test_support::FailsAt([&] { Load(diagram); }, diagram + ":3:5",
                            {"block 'g': attribute 'src' belongs to type=\"model\" blocks only"}));
}

TEST(ModelTest, DiagramFileIsNoModel) {
  test_support::ScratchDir files;
  const std::string other = files.Write("other.xml", "<diagram/>");
  const std::string diagram =
      files.Write("d.xml",
                  "<diagram>\n<blocks>\n<block name=\"m\" type=\"model\" src=\"other.xml\"/>\n"
                  "</blocks>\n</diagram>");
  EXPECT_TRUE(test_support::FailsAt([&] { Load(diagram); }, diagram + ":3:1",
                                    {"block 'm': '" + other + "' is a <diagram>"}));
}

TEST(ModelTest, ModelThatIncludesItselfDirectly) {
  test_support::ScratchDir files;
  const std::string model = files.Write("m.xml", R"(<model>
  <blocks>
    <block name="again" type="model" src="m.xml"/>
  </blocks>
</model>)");
  const std::string diagram =
      files.Write("d.xml",
                  "<diagram><blocks>\n  <block name=\"top\" type=\"model\" src=\"m.xml\"/>\n"
                  "</blocks></diagram>");
  EXPECT_TRUE(test_support::FailsAt(
      [&] { Load(diagram); }, model + ":3:5",
      {"block 'top/again': model '" + model + "' includes itself: " + model + " -> " + model}));
}

TEST(ModelTest, ModelThatIncludesItselfThroughAChain) {
  test_support::ScratchDir files;
  const std::string a = files.Write("a.xml", R"(<model><blocks>
  <block name="b" type="model" src="sub/b.xml"/>
</blocks></model>)");
  const std::string b = files.Write("sub/b.xml", R"(<model><blocks>
  <block name="g" type="Gain" k="1"/>
  <block name="a" type="model" src="../a.xml"/>
</blocks></model>)");
  const std::string diagram =
      files.Write("d.xml",
                  "<diagram><blocks>\n  <block name=\"a\" type=\"model\" src=\"a.xml\"/>\n"
                  "</blocks></diagram>");
  EXPECT_TRUE(test_support::FailsAt(
      [&] { Load(diagram); }, b + ":3:3",
      {"block 'a/b/a': model '" + a + "' includes itself: " + a + " -> " + b + " -> " + a}));
}

TEST(ModelTest, OneModelFileServesInstancesWithDifferentParameters) {
  test_support::ScratchDir files;
  files.Write("m.xml", R"(<model><parameters><parameter name="k"/></parameters><blocks>
  <block name="g" type="Gain" k="k"/>
</blocks></model>)");
  const std::string diagram = files.Write("d.xml", R"(<diagram><blocks>
  <block name="one" type="model" src="m.xml" k="1"/>
  <block name="two" type="model" src="./m.xml" k="2"/>
</blocks></diagram>)");
  const LoadedDiagram loaded = Load(diagram).loaded;
  EXPECT_EQ(Number(loaded, "one/g", "k"), 1);
  EXPECT_EQ(Number(loaded, "two/g", "k"), 2);
}

TEST(ModelTest, BareNamesAreForModelsOnly) {
  test_support::ScratchDir files;
  const std::string model = files.Write("m.xml", R"(<model>
  <ports><inport name="u"/><outport name="y"/></ports>
  <blocks><block name="g" type="Gain" k="1"/></blocks>
  <connections>
    <connect from="u" to="g.u"/>
    <connect from="g.y" to="y"/>
  </connections>
</model>)");
  const std::string diagram = files.Write("d.xml", R"(<diagram>
  <blocks><block name="m" type="model" src="m.xml"/></blocks>
  <connections>
    <connect from="u" to="m.u"/>
  </connections>
</diagram>)");
  EXPECT_TRUE(test_support::FailsAt([&] { Load(diagram); }, diagram + ":4:5",
                                    {"bad port reference 'u': expected 'block.port'"}));
}

// In cascade_step.xml: plant (cascade, tau1 = tau = 0.5) holds stage1 (tau = tau1) and stage2
// (tau = tau1 / 2, k = 2), each a first_order lag whose gain "in" has k = k / tau.
LoadedDiagram LoadCascade(std::vector<std::pair<std::string, std::string>> overrides) {
  LoadOptions options;
  options.overrides = std::move(overrides);
  return Load(test_support::SourceDir() + "/" + kDiagramPath, options).loaded;
}

TEST(ModelTest, AnOverrideReachesAModelInstanceParameter) {
  // plant.tau1 = 2: stage1's tau is 2 and stage2's tau1 / 2 = 1, so their gains are 1/2 and 2/1.
  const LoadedDiagram loaded = LoadCascade({{"plant.tau1", "2"}});
  EXPECT_EQ(Number(loaded, "plant/stage1/in", "k"), 0.5);
  EXPECT_EQ(Number(loaded, "plant/stage2/in", "k"), 2.0);
}

TEST(ModelTest, AnOverrideReachesANestedInstanceAndALeafBlock) {
  // plant/stage2.k = 4 with stage2's tau = 0.25: its input gain is 4 / 0.25 = 16; the leaf
  // override replaces the x0 attribute of plant/stage1/x.
  const LoadedDiagram loaded =
      LoadCascade({{"plant/stage2.k", "4"}, {"plant/stage1/x.x0", "0.75"}});
  EXPECT_EQ(Number(loaded, "plant/stage2/in", "k"), 16.0);
  EXPECT_EQ(Number(loaded, "plant/stage1/in", "k"), 2.0);  // untouched: 1 / 0.5
  EXPECT_EQ(FindInstance(loaded, "plant/stage1/x")->parameters.GetVector("x0"),
            std::vector<double>{0.75});
}

TEST(ModelTest, AnInstanceOverrideIsEvaluatedWhereTheInstanceIsWritten) {
  // "plant.tau1" is written in the diagram, so its value may use the diagram's parameters.
  const LoadedDiagram loaded = LoadCascade({{"plant.tau1", "4*tau"}});  // 4 * 0.5 = 2
  EXPECT_EQ(Number(loaded, "plant/stage1/in", "k"), 0.5);
}

TEST(ModelTest, AnOverrideThatNamesNothingSaysWhatExists) {
  EXPECT_TRUE(test_support::FailsAt(
      [] {
        LoadCascade({{"plant/stage9.k", "1"}});
      },
      test_support::SourceDir() + "/" + kDiagramPath + ":4:1",
      {"--set plant/stage9.k=1", "no block 'plant/stage9'", "plant/stage1/x"}));
  EXPECT_TRUE(test_support::FailsAt(
      [] {
        LoadCascade({{"plant.nothing", "1"}});
      },
      test_support::SourceDir() + "/" + kDiagramPath + ":12:5",
      {"model 'cascade'", "has no parameter 'nothing'", "tau1, tau2"}));
  EXPECT_TRUE(test_support::FailsAt(
      [] {
        LoadCascade({{"plant/stage1/x.nothing", "1"}});
      },
      test_support::SourceDir() + "/" + kModelPath + ":16:5",
      {"block 'plant/stage1/x'", "has no parameter 'nothing'"}));
}

}  // namespace
}  // namespace blocksim::loader_test
