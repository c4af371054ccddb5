#include "apps/block_docs.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "blocks/standard_blocks.h"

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

BlockType ProbeType(std::optional<int> default_width) {
  return {"Probe",
          "math",
          "a block for testing the reference",
          "y = v\nz = q",
          {Integer("width", default_width, "width of z"), Number("gain", 2.5, "V/A", "a | b")},
          [](const Parameters& p) { return std::make_unique<Probe>(p.GetInteger("width")); }};
}

TEST(BlockDocsTest, MarkdownShowsPortsFeedthroughStatesAndParameters) {
  const std::string doc = DescribeBlockType(ProbeType(3), DocStyle::kMarkdown);
  EXPECT_NE(doc.find("### Probe\n\na block for testing the reference\n"), std::string::npos) << doc;
  EXPECT_NE(doc.find("```text\ny = v\nz = q\n```"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| u | input | 1 | A |  |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| y | output | 1 | V | v |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| z | output | 3 |  | none |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("- continuous states: 2 (q, p)"), std::string::npos) << doc;
  EXPECT_NE(doc.find("- discrete states: none"), std::string::npos) << doc;
  EXPECT_NE(doc.find("- zero crossings: 1"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| width | integer | 3 |  | width of z |"), std::string::npos) << doc;
  // A '|' in a help text must not split the table cell.
  EXPECT_NE(doc.find("| gain | number | 2.5 | V/A | a \\| b |"), std::string::npos) << doc;
}

TEST(BlockDocsTest, RequiredParametersLeaveThePortsOpen) {
  const std::string doc = DescribeBlockType(ProbeType(std::nullopt), DocStyle::kText);
  EXPECT_NE(doc.find("depend on the parameters (required: width)"), std::string::npos) << doc;
  EXPECT_TRUE(std::regex_search(doc, std::regex("\n +width +integer +required +width of z\n")))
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
}

// docs/blocks.md is generated; regenerate with `cmake --build <build> --target blocks_doc`.
TEST(BlockDocsTest, DocsBlocksMdIsUpToDate) {
  const char* source_dir = std::getenv("BLOCKSIM_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr);
  std::ifstream file(std::string(source_dir) + "/docs/blocks.md", std::ios::binary);
  ASSERT_TRUE(file) << "docs/blocks.md is missing";
  std::ostringstream text;
  text << file.rdbuf();
  EXPECT_TRUE(text.str() == BlocksMarkdown(StandardBlocks()))
      << "docs/blocks.md is stale: run `cmake --build <build dir> --target blocks_doc`";
}

}  // namespace
}  // namespace blocksim
