// Compile errors found by the engine point back at the <block>, <connect> or <signal> that
// caused them, because the loader hands every element's origin to the Diagram.

#include <gtest/gtest.h>

#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

class CompileLoadedTest : public testing::Test {
 protected:
  testing::AssertionResult CompileFailsAt(const std::string& text, const std::string& line_column,
                                          const std::vector<std::string>& fragments) {
    const std::string path = files_.Write("d.xml", text);
    return test_support::FailsAt(
        [&] {
          LoadedFile file = Load(path);
          CompileLoaded(std::move(file.diagram), file.loaded);
        },
        path + ":" + line_column, fragments);
  }

  test_support::ScratchDir files_;
};

TEST_F(CompileLoadedTest, UnconnectedInputAtTheBlock) {
  EXPECT_TRUE(CompileFailsAt(R"(<diagram>
  <blocks>
    <block name="i" type="Integrator"/>
    <block name="g" type="Gain" k="2"/>
  </blocks>
  <connections>
    <connect from="i.y" to="g.u"/>
  </connections>
</diagram>)",
                             "3:5", {"input 'i.u'", "is not connected"}));
}

TEST_F(CompileLoadedTest, UnknownPortAtTheConnection) {
  EXPECT_TRUE(CompileFailsAt(R"(<diagram>
  <blocks>
    <block name="i" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="i.y" to="i.u"/>
    <connect from="i.x" to="i.u"/>
  </connections>
</diagram>)",
                             "7:5", {"block 'i' (Integrator) has no output 'x'"}));
}

TEST_F(CompileLoadedTest, InputFedTwiceAtTheSecondConnection) {
  EXPECT_TRUE(CompileFailsAt(R"(<diagram>
  <blocks>
    <block name="i" type="Integrator"/>
    <block name="j" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="i.y" to="j.u"/>
    <connect from="j.y" to="j.u"/>
    <connect from="j.y" to="i.u"/>
  </connections>
</diagram>)",
                             "8:5", {"input 'j.u' is fed twice"}));
}

TEST_F(CompileLoadedTest, WidthMismatchAtTheConnection) {
  EXPECT_TRUE(CompileFailsAt(R"(<diagram>
  <blocks>
    <block name="i" type="Integrator"/>
    <block name="fan" type="Repeat" n="3"/>
  </blocks>
  <connections>
    <connect from="i.y" to="fan.u"/>
    <connect from="fan.y" to="i.u"/>
  </connections>
</diagram>)",
                             "8:5",
                             {"width mismatch", "'fan.y' has width 3", "'i.u' has width 1"}));
}

TEST_F(CompileLoadedTest, UnconnectedModelInportInsideTheModel) {
  const std::string model = files_.Write("m.xml", R"(<model>
  <ports><inport name="r"/><outport name="y"/></ports>
  <blocks><block name="g" type="Gain" k="1"/></blocks>
  <connections>
    <connect from="r" to="g.u"/>
    <connect from="g.y" to="y"/>
  </connections>
</model>)");
  EXPECT_TRUE(CompileFailsAt(R"(<diagram>
  <blocks>
    <block name="m" type="model" src="m.xml"/>
    <block name="i" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="m.y" to="i.u"/>
  </connections>
</diagram>)",
                             "3:5", {"inport 'r' of subsystem 'm' is not connected"}));
}

TEST_F(CompileLoadedTest, LoggedSignalThatDoesNotExist) {
  const std::string body = R"(<diagram>
  <blocks>
    <block name="i" type="Integrator"/>
    <block name="fan" type="Repeat" n="3"/>
  </blocks>
  <connections>
    <connect from="i.y" to="i.u"/>
    <connect from="i.y" to="fan.u"/>
  </connections>
  <log>
    <signal port="i.y"/>
)";
  EXPECT_TRUE(CompileFailsAt(body + "    <signal port=\"i.z\"/>\n  </log>\n</diagram>", "12:5",
                             {"<signal port=\"i.z\">: block 'i' has no output 'z'"}));
  EXPECT_TRUE(CompileFailsAt(body + "    <signal port=\"fan.y\" element=\"3\"/>\n  </log>\n"
                                    "</diagram>",
                             "12:5", {"element 3 of 'fan.y' is past the signal's width 3"}));
}

TEST_F(CompileLoadedTest, WellFormedDiagramCompiles) {
  const std::string path = files_.Write("d.xml", R"(<diagram>
  <blocks>
    <block name="i" type="Integrator" x0="1"/>
    <block name="g" type="Gain" k="-1"/>
  </blocks>
  <connections>
    <connect from="i.y" to="g.u"/>
    <connect from="g.y" to="i.u"/>
  </connections>
  <log><signal port="i.y"/></log>
</diagram>)");
  LoadedFile file = Load(path);
  const CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
  EXPECT_EQ(model.num_blocks(), 2);
  EXPECT_EQ(model.continuous_initial_state(), std::vector<double>{1});
}

}  // namespace
}  // namespace blocksim::loader_test
