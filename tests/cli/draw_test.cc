// `blocksim draw`: the pictures Graphviz makes of diagrams, checked against the loaded diagram.

#include <gtest/gtest.h>
#include <png.h>

#include <regex>
#include <set>

#include "apps/diagram_graph.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

std::string Fig4() { return test_support::SourceDir() + "/diagrams/paper/fig4_disturbance.xml"; }

// The titles of the SVG groups of one class ("node", "cluster"): Graphviz names each group after
// the node or subgraph it draws.
std::multiset<std::string> GroupTitles(const std::string& svg, const std::string& kind) {
  const std::regex group("<g id=\"\\w+\" class=\"" + kind + "\">\\s*<title>([^<]*)</title>");
  std::multiset<std::string> titles;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), group); it != std::sregex_iterator();
       ++it) {
    titles.insert((*it)[1]);
  }
  return titles;
}

size_t CountOf(const std::string& text, const std::string& piece) {
  size_t count = 0;
  for (size_t at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1)) {
    ++count;
  }
  return count;
}

// What the picture of `diagram` must hold when subsystems are opened `depth` levels deep: a node
// per leaf block, per closed subsystem and per port of an open subsystem (named as the
// enclosing diagram refers to it), a cluster per open subsystem, an edge per connection.
struct Expected {
  std::multiset<std::string> nodes;
  std::multiset<std::string> clusters;
  size_t edges = 0;
};

void Collect(const Diagram& diagram, const std::string& prefix, int depth, Expected& expected) {
  expected.edges += diagram.connections().size();
  for (const Diagram::BlockEntry& entry : diagram.blocks()) {
    const std::string full_name = prefix + entry.name;
    if (entry.block || depth == 0) {
      expected.nodes.insert(full_name);
      continue;
    }
    expected.clusters.insert("cluster " + full_name);
    for (const auto& port : entry.subsystem->inports())
      expected.nodes.insert(full_name + "." + port.name);
    for (const auto& port : entry.subsystem->outports())
      expected.nodes.insert(full_name + "." + port.name);
    Collect(*entry.subsystem, full_name + "/", depth - 1, expected);
  }
}

Expected ExpectedPicture(const std::string& file, int depth) {
  const LoadedFile loaded_file = LoadDiagram(file, StandardBlocks());
  Expected expected;
  Collect(loaded_file.diagram, "", depth, expected);
  return expected;
}

class DrawTest : public ::testing::Test {
 protected:
  std::string Output(const std::string& name) const { return dir_.path() + "/" + name; }

  // Draws `file` to an SVG and returns its text; fails the test when the command fails or writes
  // anything to stderr (Graphviz's warnings included).
  std::string Svg(const std::string& file, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"draw", file, "-o", Output("diagram.svg")};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult result = Cli(args);
    EXPECT_EQ(result.code, kExitOk) << result.err;
    EXPECT_EQ(result.err, "");
    return test_support::ReadFile(Output("diagram.svg"));
  }

  test_support::ScratchDir dir_;
};

TEST_F(DrawTest, EveryLeafBlockAndConnectionOfFig4IsDrawn) {
  const Expected expected = ExpectedPicture(Fig4(), kAllLevels);
  const std::string svg = Svg(Fig4());
  EXPECT_EQ(GroupTitles(svg, "node"), expected.nodes);
  EXPECT_EQ(CountOf(svg, "class=\"edge\""), expected.edges);
  // Spot checks that the expectation itself is what the file says.
  EXPECT_EQ(expected.nodes.count("nleso/eso"), 1u);
  EXPECT_EQ(expected.nodes.count("leso_drive.y_measured"), 1u);
  EXPECT_EQ(expected.edges, 18u + 4 * 10u);
}

TEST_F(DrawTest, SubsystemsAreLabelledClusters) {
  const std::string svg = Svg(Fig4());
  EXPECT_EQ(GroupTitles(svg, "cluster"), ExpectedPicture(Fig4(), kAllLevels).clusters);
  EXPECT_EQ(CountOf(svg, "class=\"cluster\""), 4u);
  EXPECT_NE(svg.find("eadrc_nleso.xml"), std::string::npos);
  EXPECT_NE(svg.find("pmdc_drive.xml"), std::string::npos);
}

TEST_F(DrawTest, BlocksShowTypeKeyParametersAndPorts) {
  const std::string svg = Svg(Fig4());
  EXPECT_NE(svg.find(">Nleso<"), std::string::npos);
  EXPECT_NE(svg.find(">x0=[0.5 0 0]<"), std::string::npos);  // a parameter set by the model
  EXPECT_NE(svg.find(">after=2<"), std::string::npos);
  EXPECT_NE(svg.find(">u_applied<"), std::string::npos);  // a port name
  EXPECT_EQ(svg.find(">order=2<"), std::string::npos);    // written, but the default
  EXPECT_NE(svg.find(">[3]<"), std::string::npos);        // a vector wire (the ESO's xhat)
}

TEST_F(DrawTest, DepthZeroDrawsEachTopLevelBlockAsOneBox) {
  const LoadedFile loaded_file = LoadDiagram(Fig4(), StandardBlocks());
  const std::string svg = Svg(Fig4(), {"--depth", "0"});
  std::multiset<std::string> top_level;
  for (const auto& entry : loaded_file.diagram.blocks()) top_level.insert(entry.name);
  EXPECT_EQ(GroupTitles(svg, "node"), top_level);
  EXPECT_EQ(CountOf(svg, "class=\"edge\""), loaded_file.diagram.connections().size());
  EXPECT_EQ(CountOf(svg, "class=\"cluster\""), 0u);
  EXPECT_NE(svg.find(">y_measured<"), std::string::npos);  // a closed subsystem's port
}

TEST_F(DrawTest, DepthOpensThatManyLevelsOfNestedModels) {
  dir_.Write("models/inner.xml", R"(<model name="inner">
  <ports><inport name="u"/><outport name="y"/></ports>
  <blocks><block name="gain" type="Gain" k="2"/></blocks>
  <connections><connect from="u" to="gain.u"/><connect from="gain.y" to="y"/></connections>
</model>)");
  dir_.Write("models/outer.xml", R"(<model name="outer">
  <ports><inport name="u"/><outport name="y"/></ports>
  <blocks><block name="core" type="model" src="inner.xml"/></blocks>
  <connections><connect from="u" to="core.u"/><connect from="core.y" to="y"/></connections>
</model>)");
  const std::string diagram = dir_.Write("nested.xml", R"(<diagram name="nested">
  <blocks>
    <block name="ref" type="Step"/>
    <block name="sys" type="model" src="models/outer.xml"/>
    <block name="ise" type="Ise"/>
  </blocks>
  <connections>
    <connect from="ref.y" to="sys.u"/>
    <connect from="ref.y" to="ise.r"/>
    <connect from="sys.y" to="ise.y"/>
  </connections>
</diagram>)");
  for (const int depth : {0, 1, 2}) {
    SCOPED_TRACE(depth);
    const Expected expected = ExpectedPicture(diagram, depth);
    const std::string svg = Svg(diagram, {"--depth", std::to_string(depth)});
    EXPECT_EQ(GroupTitles(svg, "node"), expected.nodes);
    EXPECT_EQ(GroupTitles(svg, "cluster"), expected.clusters);
    EXPECT_EQ(CountOf(svg, "class=\"edge\""), expected.edges);
    EXPECT_EQ(expected.clusters.size(), static_cast<size_t>(depth));
  }
  EXPECT_EQ(Svg(diagram), Svg(diagram, {"--depth", "2"}));  // the default opens every level
}

TEST_F(DrawTest, PngIsAValidImageOfSensibleSize) {
  const CliResult result = Cli({"draw", Fig4(), "-o", Output("diagram.png")});
  ASSERT_EQ(result.code, kExitOk) << result.err;
  EXPECT_EQ(result.err, "");
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&image, Output("diagram.png").c_str()));
  EXPECT_GT(image.width, 500u);
  EXPECT_GT(image.height, 300u);
  EXPECT_LT(image.width, 10000u);
  EXPECT_LT(image.height, 10000u);
  png_image_free(&image);
}

TEST_F(DrawTest, WritesOnlyTheImageAndCreatesItsDirectory) {
  const CliResult result = Cli({"draw", Fig4(), "-o", Output("pictures/fig4.svg")});
  ASSERT_EQ(result.code, kExitOk) << result.err;
  EXPECT_EQ(FilesUnder(dir_.path()), std::vector<std::string>{"pictures/fig4.svg"});
  EXPECT_EQ(test_support::ReadFile(Output("pictures/fig4.svg")).rfind("<?xml", 0), 0u);
}

TEST_F(DrawTest, UnknownExtensionIsAnErrorAndWritesNothing) {
  const CliResult result = Cli({"draw", Fig4(), "-o", Output("diagram.pdf")});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find("'.pdf'"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(".svg or .png"), std::string::npos) << result.err;
  EXPECT_EQ(FilesUnder(dir_.path()), std::vector<std::string>{});
  EXPECT_EQ(Cli({"draw", Fig4(), "-o", Output("diagram")}).code, kExitFailure);
  EXPECT_EQ(FilesUnder(dir_.path()), std::vector<std::string>{});
}

TEST_F(DrawTest, MissingDiagramIsAnError) {
  const std::string missing = dir_.path() + "/none.xml";
  const CliResult result = Cli({"draw", missing, "-o", Output("diagram.svg")});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find("cannot open '" + missing + "'"), std::string::npos) << result.err;
  EXPECT_EQ(FilesUnder(dir_.path()), std::vector<std::string>{});
}

TEST_F(DrawTest, WiringToUnknownPortsIsAnErrorAtTheConnection) {
  const std::string diagram = dir_.Write("bad.xml", R"(<diagram name="bad">
  <blocks><block name="ref" type="Step"/><block name="ise" type="Ise"/></blocks>
  <connections>
    <connect from="ref.y" to="ise.nope"/>
  </connections>
</diagram>)");
  const CliResult result = Cli({"draw", diagram, "-o", Output("diagram.svg")});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(std::regex_search(result.err, std::regex(R"(bad\.xml:4:\d+: error: .*'nope')")))
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(Output("diagram.svg")));
}

TEST_F(DrawTest, HelpListsTheCommandAndItsOptions) {
  EXPECT_TRUE(std::regex_search(Cli({"--help"}).out, std::regex(R"(\n\s+draw\s)")));
  const CliResult help = Cli({"draw", "--help"});
  EXPECT_EQ(help.code, kExitOk);
  EXPECT_NE(help.out.find("--depth"), std::string::npos) << help.out;
}

TEST_F(DrawTest, UsageErrorsExitWithTwo) {
  EXPECT_EQ(Cli({"draw", Fig4()}).code, kExitUsage);  // no -o
  EXPECT_EQ(Cli({"draw", Fig4(), "-o", Output("d.svg"), "--depth", "-1"}).code, kExitUsage);
  EXPECT_EQ(FilesUnder(dir_.path()), std::vector<std::string>{});
}

}  // namespace
}  // namespace blocksim
