// One test per kind of bad input the loader reports, each checking the exact file:line:column
// and that the message names the element, attribute, block and parameter concerned. Columns are
// those of the element's '<' (attributes have no position of their own).

#include <gtest/gtest.h>

#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

class LoaderErrorTest : public testing::Test {
 protected:
  // Writes `text` as d.xml and checks that loading it fails at `line:column`.
  testing::AssertionResult LoadFailsAt(const std::string& text, const std::string& line_column,
                                       const std::vector<std::string>& fragments,
                                       const LoadOptions& options = {}) {
    const std::string path = files_.Write("d.xml", text);
    return test_support::FailsAt([&] { Load(path, options); }, path + ":" + line_column, fragments);
  }

  test_support::ScratchDir files_;
};

TEST_F(LoaderErrorTest, MissingFile) {
  const std::string path = files_.path() + "/none.xml";
  EXPECT_TRUE(test_support::FailsAt([&] { Load(path); }, path, {"cannot open '" + path + "'"}));
}

TEST_F(LoaderErrorTest, MalformedXml) {
  // <block> is not closed; the parser stops at the name in "</blocks>".
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="g" type="Gain" k="1">
  </blocks>
</diagram>)",
                          "4:5", {"malformed XML", "mismatch"}));
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <blocks>\n    <block name=g/>", "3:17",
                          {"malformed XML", "attribute"}));
}

TEST_F(LoaderErrorTest, WrongRootElement) {
  EXPECT_TRUE(LoadFailsAt("<!-- c -->\n<diagrams/>", "2:1",
                          {"root element must be <diagram> or <model>, got <diagrams>"}));
}

TEST_F(LoaderErrorTest, ModelFileLoadedAsDiagram) {
  EXPECT_TRUE(LoadFailsAt("<model name=\"m\"/>", "1:1", {"is a <model>", "type=\"model\""}));
}

TEST_F(LoaderErrorTest, UnknownElement) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocs/>
</diagram>)",
                          "2:3",
                          {"<diagram> has no element <blocs>",
                           "<parameters>, <simulation>, <blocks>, <connections>, <log>, "
                           "<figure>"}));
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <blok name="g" type="Gain"/>
  </blocks>
</diagram>)",
                          "3:5", {"<blocks> has no element <blok>", "<block>"}));
}

TEST_F(LoaderErrorTest, ElementsOutOfOrderOrRepeated) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks/>
  <parameters/>
</diagram>)",
                          "3:3", {"<parameters> is out of order", "<parameters>, <simulation>"}));
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks/>
  <blocks/>
</diagram>)",
                          "3:3", {"<blocks> appears twice in <diagram>"}));
}

TEST_F(LoaderErrorTest, UnknownAttribute) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="g" type="Gain" k="1"/>
    <block name="i" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="g.y" to="i.u" via="x"/>
  </connections>
</diagram>)",
                          "7:5", {"<connect> has no attribute 'via'", "from, to"}));
  EXPECT_TRUE(LoadFailsAt("<diagram title=\"x\"/>", "1:1",
                          {"<diagram> has no attribute 'title' (its attributes: name)"}));
}

TEST_F(LoaderErrorTest, MissingAttribute) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <connections>
    <connect from="g.y"/>
  </connections>
</diagram>)",
                          "3:5", {"<connect> needs attribute 'to'"}));
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block type="Gain" k="1"/>
  </blocks>
</diagram>)",
                          "3:5", {"<block> needs attribute 'name'"}));
}

TEST_F(LoaderErrorTest, UnknownBlockTypeSuggestsTheClosest) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
      <block name="g" type="Gian" k="1"/>
  </blocks>
</diagram>)",
                          "3:7", {"block 'g': unknown block type 'Gian' (did you mean 'Gain'?)"}));
}

TEST_F(LoaderErrorTest, UnknownParameter) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="g" type="Gain" k="1" gain="2"/>
  </blocks>
</diagram>)",
                          "3:5", {"block 'g': Gain has no parameter 'gain' (its parameters: k)"}));
}

TEST_F(LoaderErrorTest, MissingRequiredParameter) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="g" type="Gain"/>
  </blocks>
</diagram>)",
                          "3:5", {"block 'g': Gain needs parameter 'k'"}));
}

TEST_F(LoaderErrorTest, ValueThatIsNotAnExpression) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="g" type="Gain" k="3*"/>
  </blocks>
</diagram>)",
                          "3:5", {"block 'g': parameter 'k': cannot evaluate '3*'", "position"}));
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="g" type="Gain" k=""/>
  </blocks>
</diagram>)",
                          "3:5", {"block 'g': parameter 'k' is empty"}));
}

TEST_F(LoaderErrorTest, UndefinedNameInExpression) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <parameters>
    <parameter name="omega0" value="35"/>
  </parameters>
  <blocks>
    <block name="g" type="Gain" k="2*omega1"/>
  </blocks>
</diagram>)",
                          "6:5",
                          {"block 'g': parameter 'k': undefined name 'omega1' in '2*omega1'",
                           "names defined here: omega0"}));
}

TEST_F(LoaderErrorTest, ValueOfTheWrongKind) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="g" type="Gain" k="1 2"/>
  </blocks>
</diagram>)",
                          "3:5", {"block 'g': parameter 'k' must be one number, got 2 values"}));
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="r" type="Repeat" n="5/2"/>
  </blocks>
</diagram>)",
                          "3:5", {"block 'r': parameter 'n' must be a whole number, got 2.5"}));
}

TEST_F(LoaderErrorTest, ValueTheBlockRejects) {
  // Text is taken literally and handed to the block, whose constructor rejects it.
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <blocks>
    <block name="s" type="Sum" signs="+*"/>
  </blocks>
</diagram>)",
                          "3:5", {"block 's': signs must be '+' or '-'"}));
}

TEST_F(LoaderErrorTest, BadPortReference) {
  const std::string head = R"(<diagram>
  <blocks>
    <block name="g" type="Gain" k="1"/>
  </blocks>
  <connections>
)";
  EXPECT_TRUE(LoadFailsAt(head + R"(    <connect from="g" to="g.u"/>
  </connections>
</diagram>)",
                          "6:5",
                          {"attribute 'from' of <connect>: bad port reference 'g': expected "
                           "'block.port'"}));
  EXPECT_TRUE(LoadFailsAt(head + R"(    <connect from="g.y" to="g.u.v"/>
  </connections>
</diagram>)",
                          "6:5", {"attribute 'to' of <connect>", "bad port reference 'g.u.v'"}));
}

TEST_F(LoaderErrorTest, DuplicateBlockNameAtTheSecondBlock) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram name="twice">
  <blocks>
    <block name="g" type="Gain" k="1"/>
    <block name="g" type="Gain" k="2"/>
  </blocks>
</diagram>)",
                          "4:5", {"duplicate block name 'g' in diagram 'twice'"}));
}

TEST_F(LoaderErrorTest, BadParameterDefinitions) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <parameters>
    <parameter name="2x" value="1"/>
  </parameters>
</diagram>)",
                          "3:5", {"parameter name '2x' must be letters, digits and '_'"}));
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <parameters>
    <parameter name="sin" value="1"/>
  </parameters>
</diagram>)",
                          "3:5", {"parameter name 'sin' is taken by a function"}));
  const std::string path = files_.Write("d.xml", R"(<diagram>
  <parameters>
    <parameter name="a" value="1"/>
    <parameter name="a" value="2"/>
  </parameters>
</diagram>)");
  EXPECT_TRUE(
      test_support::FailsAt([&] { Load(path); }, path + ":4:5",
                            {"parameter 'a' is defined twice (first at " + path + ":3:5)"}));
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <parameters>
    <parameter name="a"/>
  </parameters>
</diagram>)",
                          "3:5", {"<parameter> needs attribute 'value'"}));
}

TEST_F(LoaderErrorTest, ParameterThatDoesNotEvaluate) {
  // A parameter sees only those before it.
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <parameters>
    <parameter name="a" value="2*b"/>
    <parameter name="b" value="1"/>
  </parameters>
</diagram>)",
                          "3:5",
                          {"parameter 'a': undefined name 'b' in '2*b' (names defined here: "
                           "none)"}));
}

TEST_F(LoaderErrorTest, OverrideNamingNoParameter) {
  LoadOptions options;
  options.overrides = {{"omega1", "50"}};
  EXPECT_TRUE(LoadFailsAt(R"(<diagram name="fig">
  <parameters>
    <parameter name="omega0" value="35"/>
  </parameters>
</diagram>)",
                          "1:1",
                          {"--set omega1=50: diagram 'fig' has no parameter 'omega1' (its "
                           "parameters: omega0)"},
                          options));
}

TEST_F(LoaderErrorTest, OverrideThatDoesNotEvaluate) {
  LoadOptions options;
  options.overrides = {{"omega0", "2*w"}};
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <parameters>
    <parameter name="omega0" value="35"/>
  </parameters>
</diagram>)",
                          "3:5", {"--set omega0=2*w: undefined name 'w'"}, options));
}

TEST_F(LoaderErrorTest, UnknownSolverListsTheSolvers) {
  EXPECT_TRUE(LoadFailsAt(
      R"(<diagram>
  <simulation stop="1" solver="rk5"/>
</diagram>)",
      "2:3", {"attribute 'solver' of <simulation>: unknown solver 'rk5'", "euler, rk4, dopri5"}));
}

TEST_F(LoaderErrorTest, SimulationSettingsOutOfRange) {
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <simulation step=\"-1e-3\"/>\n</diagram>", "2:3",
                          {"attribute 'step' of <simulation> must be positive, got -0.001"}));
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <simulation start=\"2\" stop=\"1\"/>\n</diagram>", "2:3",
                          {"<simulation> stop (1) must be after start (2)"}));
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <simulation stop=\"inf\"/>\n</diagram>", "2:3",
                          {"attribute 'stop' of <simulation> must be finite, got inf"}));
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <simulation stop=\"1e400\"/>\n</diagram>", "2:3",
                          {"attribute 'stop' of <simulation>: the number '1e400' overflows"}));
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <simulation stop=\"T\"/>\n</diagram>", "2:3",
                          {"attribute 'stop' of <simulation>: undefined name 'T'"}));
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <simulation seed=\"-1\"/>\n</diagram>", "2:3",
                          {"attribute 'seed' of <simulation> must be a whole number"}));
}

TEST_F(LoaderErrorTest, BadLogEntries) {
  const std::string head = "<diagram>\n  <log>\n";
  EXPECT_TRUE(LoadFailsAt(head + "    <signal port=\"motor\"/>\n  </log>\n</diagram>", "3:5",
                          {"attribute 'port' of <signal>: bad port reference 'motor'"}));
  EXPECT_TRUE(LoadFailsAt(head + "    <signal port=\"m.y\" element=\"1.5\"/>\n  </log>\n</diagram>",
                          "3:5", {"attribute 'element' of <signal> must be a whole number"}));
  const std::string path = files_.Write(
      "d.xml", head +
                   "    <signal port=\"a.y\" as=\"w\"/>\n    <signal port=\"b.y\" as=\"w\"/>\n"
                   "  </log>\n</diagram>");
  EXPECT_TRUE(
      test_support::FailsAt([&] { Load(path); }, path + ":4:5",
                            {"signal name 'w' is logged twice (first at " + path + ":3:5)"}));
}

TEST_F(LoaderErrorTest, FigureLineOfASignalNotLogged) {
  EXPECT_TRUE(LoadFailsAt(R"(<diagram>
  <log>
    <signal port="m.y" as="omega"/>
  </log>
  <figure file="f.png">
    <axes>
      <line signal="omega"/>
      <line signal="omegaa"/>
    </axes>
  </figure>
</diagram>)",
                          "8:7",
                          {"<line> plots signal 'omegaa', which no <signal> logs (logged: "
                           "omega)"}));
}

TEST_F(LoaderErrorTest, TextContent) {
  EXPECT_TRUE(LoadFailsAt("<diagram>\n  <blocks>Gain</blocks>\n</diagram>", "2:11",
                          {"unexpected text in <blocks>"}));
}

}  // namespace
}  // namespace blocksim::loader_test
