#include "tests/docs/doc_blocks.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace blocksim::docs_test {
namespace {

TEST(ExtractBlocks, ReadsLanguageMarkerLineAndText) {
  const std::string markdown =
      "Run it:\n"
      "\n"
      "```sh\n"
      "blocksim run a.xml\n"
      "```\n"
      "<!-- output varies=\"[0-9.]+ s\" -->\n"
      "```text\n"
      "a: 10 steps, 0.1 s\n"
      "```\n"
      "- a list item:\n"
      "  <!-- not run: needs a cluster -->\n"
      "  ```sh\n"
      "  sbatch x\n"
      "  ```\n";
  const std::vector<DocBlock> blocks = ExtractBlocks("doc.md", markdown);
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(Where(blocks[0]), "doc.md:3");
  EXPECT_EQ(blocks[0].language, "sh");
  EXPECT_EQ(blocks[0].marker.kind, MarkerKind::kNone);
  EXPECT_EQ(blocks[0].text, "blocksim run a.xml\n");
  EXPECT_EQ(blocks[1].marker.kind, MarkerKind::kOutput);
  EXPECT_EQ(blocks[1].marker.varies, "[0-9.]+ s");
  EXPECT_EQ(blocks[2].line, 12);
  EXPECT_EQ(blocks[2].marker.kind, MarkerKind::kNotRun);
  EXPECT_EQ(blocks[2].marker.argument, "needs a cluster");
  EXPECT_EQ(blocks[2].text, "sbatch x\n");  // the item's indentation removed
}

TEST(ExtractBlocks, AMarkerCountsOnlyOnTheLineJustBeforeTheFence) {
  const std::vector<DocBlock> blocks =
      ExtractBlocks("doc.md", "<!-- fragment -->\n\n```xml\n<a/>\n```\n");
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].marker.kind, MarkerKind::kNone);
}

TEST(ExtractBlocks, RefusesAnUnknownMarkerWithItsLine) {
  try {
    ExtractBlocks("doc.md", "text\n<!-- ilustrative: typo -->\n```sh\nx\n```\n");
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              "doc.md:2: unknown marker 'ilustrative: typo' (see docs/README.md)");
  }
}

TEST(ExtractBlocks, RefusesAnOpenFence) {
  EXPECT_THROW(ExtractBlocks("doc.md", "```sh\nx\n"), std::runtime_error);
}

TEST(ParseMarker, ReadsEveryKind) {
  EXPECT_EQ(ParseMarker("exit 2").kind, MarkerKind::kExit);
  EXPECT_EQ(ParseMarker("exit 2").argument, "2");
  EXPECT_EQ(ParseMarker("fragment").kind, MarkerKind::kFragment);
  EXPECT_EQ(ParseMarker("copy of a/b.xml").argument, "a/b.xml");
  EXPECT_EQ(ParseMarker("excerpt of a/b.xml").kind, MarkerKind::kExcerptOf);
  EXPECT_EQ(ParseMarker("save as diagrams/x.xml").kind, MarkerKind::kSaveAs);
  EXPECT_EQ(ParseMarker("illustrative: pseudo-code").argument, "pseudo-code");
}

TEST(ParseMarker, AReasonIsRequired) {
  EXPECT_THROW(ParseMarker("not run:"), std::runtime_error);
  EXPECT_THROW(ParseMarker("illustrative: "), std::runtime_error);
}

}  // namespace
}  // namespace blocksim::docs_test
