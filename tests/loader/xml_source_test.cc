#include "core/loader/xml_source.h"

#include <gtest/gtest.h>

#include "core/loader/xml_tree.h"
#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

TEST(XmlSourceTest, OffsetsBecomeLinesAndColumns) {
  const XmlSource source("f.xml", "ab\ncd\n\nef");
  EXPECT_EQ(source.At(0).where, "f.xml:1:1");
  EXPECT_EQ(source.At(1).where, "f.xml:1:2");
  EXPECT_EQ(source.At(2).where, "f.xml:1:3");  // the newline itself ends line 1
  EXPECT_EQ(source.At(3).where, "f.xml:2:1");
  EXPECT_EQ(source.At(6).where, "f.xml:3:1");
  EXPECT_EQ(source.At(8).where, "f.xml:4:2");
  EXPECT_EQ(source.At(100).where, "f.xml:4:3");  // past the end: after the last character
}

TEST(XmlSourceTest, ColumnsCountCharactersNotBytes) {
  // "ω" is two bytes in UTF-8, "€" three; the 'x' after them is the third character.
  const XmlSource source("f.xml", "\xCF\x89\xE2\x82\xACx");
  EXPECT_EQ(source.At(5).where, "f.xml:1:3");
}

TEST(XmlSourceTest, MissingFileNamesThePath) {
  EXPECT_TRUE(test_support::FailsAt([] { XmlSource::Read("no/such/file.xml"); }, "no/such/file.xml",
                                    {"cannot open 'no/such/file.xml'"}));
}

TEST(XmlTreeTest, ElementsKeepTheOriginOfTheirOpeningBracket) {
  const XmlSource source("f.xml", "<a>\n  <b x=\"1\" y=''/>\n\t<c/></a>");
  const XmlElement root = ParseXml(source);
  EXPECT_EQ(root.origin.where, "f.xml:1:1");
  ASSERT_EQ(root.children.size(), 2u);
  EXPECT_EQ(root.children[0].origin.where, "f.xml:2:3");
  EXPECT_EQ(root.children[1].origin.where, "f.xml:3:2");
  ASSERT_NE(root.children[0].Find("y"), nullptr);
  EXPECT_EQ(*root.children[0].Find("y"), "");  // present though empty
  EXPECT_EQ(root.children[0].Find("z"), nullptr);
}

TEST(XmlTreeTest, MalformedXmlIsReportedWhereTheParserStopped) {
  // The parser notices the mismatch at the name in "</a>": line 3, column 3.
  const XmlSource source("f.xml", "<a>\n  <b>\n</a>");
  EXPECT_TRUE(test_support::FailsAt([&] { ParseXml(source); }, "f.xml:3:3",
                                    {"malformed XML", "Start-end tags mismatch"}));
}

TEST(XmlTreeTest, RejectsRepeatedAttributes) {
  const XmlSource source("f.xml", "<a>\n <b k=\"1\" k=\"2\"/></a>");
  EXPECT_TRUE(test_support::FailsAt([&] { ParseXml(source); }, "f.xml:2:2",
                                    {"attribute 'k' of <b> is given twice"}));
}

TEST(XmlTreeTest, RejectsTextContentAtTheText) {
  const XmlSource source("f.xml", "<a>\n  <b>  oops</b></a>");
  EXPECT_TRUE(test_support::FailsAt([&] { ParseXml(source); }, "f.xml:2:6",
                                    {"unexpected text in <b>", "attributes"}));
}

TEST(XmlTreeTest, IgnoresCommentsAndBlankText) {
  const XmlSource source("f.xml", "<?xml version=\"1.0\"?>\n<!-- c -->\n<a>\n  <!-- d -->\n</a>\n");
  const XmlElement root = ParseXml(source);
  EXPECT_EQ(root.name, "a");
  EXPECT_TRUE(root.children.empty());
  EXPECT_EQ(root.origin.where, "f.xml:3:1");
}

}  // namespace
}  // namespace blocksim::loader_test
