#include "apps/block_docs.h"

#include <gtest/gtest.h>

#include <regex>

#include "blocks/standard_blocks.h"
#include "tests/support/source_tree.h"

namespace blocksim {
namespace {

// Two inputs; y reads only v at the same instant, z is computed from the state alone.
class Probe : public Block {
 public:
  explicit Probe(int width) : Block("Probe") {
    DeclareInput("u", 1, "A");
    DeclareInput("v", 1);
    DeclareOutput("y", 1, "V", Feedthrough::Of({1}));
    DeclareOutput("z", width, "", Feedthrough::None());
    DeclareContinuousState(Eigen::VectorXd::Zero(2), {"q", "p"});
    DeclareZeroCrossings(1);
  }
  void CalcOutput(int, const Context&, VectorRef) const override {}
};

// `default_width`: the default of width, or none (required).
BlockType ProbeType(std::optional<double> default_width, Parameters example = {}) {
  std::optional<ParameterValue> width_default;
  if (default_width) width_default = *default_width;
  return {"Probe",
          BlockCategory::kMath,
          "a block for testing the reference",
          "y = v\nz = q",
          {{"width", ParameterKind::kInteger, width_default, "", "width of z", "must be at least 1",
            false},
           {"gain", ParameterKind::kNumber, 2.5, "V/A", "a | b", "must be finite", true}},
          [](const Parameters& p) { return std::make_unique<Probe>(p.GetInteger("width")); },
          std::move(example)};
}

TEST(BlockDocsTest, MarkdownShowsPortsFeedthroughStatesAndParameters) {
  const std::string doc = DescribeBlockType(ProbeType(3), DocStyle::kMarkdown);
  EXPECT_NE(doc.find("### Probe\n\na block for testing the reference\n"), std::string::npos) << doc;
  EXPECT_NE(doc.find("**Ports (with the default parameters)**"), std::string::npos) << doc;
  EXPECT_NE(doc.find("```text\ny = v\nz = q\n```"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| u | input | 1 | A |  |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| y | output | 1 | V | v |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| z | output | 3 |  | none |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("- continuous states: 2 (q, p)"), std::string::npos) << doc;
  EXPECT_NE(doc.find("- discrete states: none"), std::string::npos) << doc;
  EXPECT_NE(doc.find("- zero crossings: 1"), std::string::npos) << doc;
  // Each parameter's rule (without its "must be") and whether a run may change it.
  EXPECT_NE(doc.find("| parameter | kind | default | unit | must be | tunable | description |"),
            std::string::npos)
      << doc;
  EXPECT_NE(doc.find("| width | integer | 3 |  | at least 1 | no | width of z |"),
            std::string::npos)
      << doc;
  // A '|' in a help text must not split the table cell.
  EXPECT_NE(doc.find("| gain | number | 2.5 | V/A | finite | yes | a \\| b |"), std::string::npos)
      << doc;
  EXPECT_EQ(doc.find("Example"), std::string::npos) << doc;  // nothing is required
}

// A type with required parameters is shown built from its example, which is listed.
TEST(BlockDocsTest, PortsFollowTheExample) {
  const std::string doc =
      DescribeBlockType(ProbeType(std::nullopt, {{"width", 2.0}}), DocStyle::kMarkdown);
  EXPECT_NE(doc.find("**Ports (with the example parameters)**"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| z | output | 2 |  | none |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| width | integer | required |  | at least 1 | no | width of z |"),
            std::string::npos)
      << doc;
  EXPECT_NE(doc.find("**Example**\n\n`width = 2`\n"), std::string::npos) << doc;
  const std::string text =
      DescribeBlockType(ProbeType(std::nullopt, {{"width", 2.0}}), DocStyle::kText);
  EXPECT_NE(text.find("Probe (math)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nExample:\n  width = 2\n"), std::string::npos) << text;
}

TEST(BlockDocsTest, RequiredParametersLeaveThePortsOpen) {
  const std::string doc = DescribeBlockType(ProbeType(std::nullopt), DocStyle::kText);
  EXPECT_NE(doc.find("depend on the parameters (required: width)"), std::string::npos) << doc;
  EXPECT_TRUE(std::regex_search(
      doc, std::regex("\n +width +integer +required +at least 1 +no +width of z\n")))
      << doc;
  EXPECT_EQ(doc.find("output"), std::string::npos) << doc;
}

TEST(BlockDocsTest, ListingHasEveryRegisteredType) {
  const std::string listing = ListBlockTypes(StandardBlocks());
  const std::string doc = BlocksMarkdown(StandardBlocks());
  ASSERT_FALSE(StandardBlocks().All().empty());
  for (const BlockType* type : StandardBlocks().All()) {
    EXPECT_NE(listing.find("\n" + type->name + " "), std::string::npos) << type->name;
    EXPECT_NE(doc.find("\n### " + type->name + "\n"), std::string::npos) << type->name;
  }
  // Categories in their fixed order, each a section.
  size_t previous = 0;
  for (BlockCategory category : AllBlockCategories()) {
    const size_t section = doc.find("\n## " + std::string(ToString(category)) + "\n");
    ASSERT_NE(section, std::string::npos) << ToString(category);
    EXPECT_GT(section, previous) << ToString(category);
    previous = section;
  }
}

// docs/blocks.md is generated; regenerate with `cmake --build <build> --target blocks_doc`.
TEST(BlockDocsTest, DocsBlocksMdIsUpToDate) {
  const std::string text = test_support::ReadFile(test_support::SourceDir() + "/docs/blocks.md");
  ASSERT_FALSE(text.empty()) << "docs/blocks.md is missing";
  EXPECT_TRUE(text == BlocksMarkdown(StandardBlocks()))
      << "docs/blocks.md is stale: run `cmake --build <build dir> --target blocks_doc`";
}

}  // namespace
}  // namespace blocksim
