// Inputs that tests/fuzz/fuzz_loader (or a review of what it could reach) found the loader
// mishandling, each now rejected with a blocksim::Error at the exact file:line:column.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/loader/expression.h"
#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

class FuzzFindingsTest : public LoadFailureTest {};

std::string Repeat(const std::string& text, int times) {
  std::string repeated;
  for (int i = 0; i < times; ++i) repeated += text;
  return repeated;
}

TEST_F(FuzzFindingsTest, DeepNestingIsRejectedAtTheLimit) {
  // 20,000 nested elements once overflowed the stack while the tree was converted. "<diagram>"
  // takes columns 1-9 and each "<a>" three more, so the 33rd element starts at column 103.
  const std::string text =
      "<diagram>" + Repeat("<a>", 20000) + Repeat("</a>", 20000) + "</diagram>";
  EXPECT_TRUE(LoadFailsAt(text, "1:103", {"<a> is nested 33 elements deep", "at most 32 levels"}));
}

TEST_F(FuzzFindingsTest, NestingWithinTheLimitReachesTheFormatChecks) {
  const std::string text = "<diagram>" + Repeat("<a>", 31) + Repeat("</a>", 31) + "</diagram>";
  EXPECT_TRUE(LoadFailsAt(text, "1:10", {"<diagram> has no element <a>"}));
}

TEST_F(FuzzFindingsTest, NulCharacterReferenceIsRejected) {
  // pugixml decodes "&#0;" to a NUL that ended the value: value="3&#0;5" read as 3.
  const std::string parameters = "<diagram>\n  <parameters>\n    <parameter name=\"k\" value=\"3";
  EXPECT_TRUE(LoadFailsAt(parameters + "&#0;5\"/>\n  </parameters>\n</diagram>", "3:33",
                          {"character reference '&#0;' is to U+0000", "XML does not allow"}));
  EXPECT_TRUE(LoadFailsAt(parameters + "&#x00;5\"/>\n  </parameters>\n</diagram>", "3:33",
                          {"'&#x00;' is to U+0000"}));
}

TEST_F(FuzzFindingsTest, ControlCharactersAreRejected) {
  // A vertical tab, raw or as a reference, would reach the expression "1\v2".
  EXPECT_TRUE(LoadFailsAt("<diagram>\n <parameters><parameter name=\"k\" value=\"1\v2\"/>", "2:42",
                          {"control character U+000B is not allowed"}));
  EXPECT_TRUE(LoadFailsAt("<diagram name=\"a&#11;b\"/>", "1:17", {"'&#11;' is to U+000B"}));
  // A raw NUL ended the document for pugixml, so anything after it went unread.
  EXPECT_TRUE(LoadFailsAt(std::string("<diagram/>\0<junk", 16), "1:11",
                          {"control character U+0000 is not allowed"}));
}

TEST_F(FuzzFindingsTest, ReferencesToNonCharactersAreRejected) {
  EXPECT_TRUE(LoadFailsAt("<diagram name=\"&#xD800;\"/>", "1:16", {"is to U+D800"}));
  EXPECT_TRUE(LoadFailsAt("<diagram name=\"&#x110000;\"/>", "1:16", {"is to U+110000"}));
  // A number too long for any integer type saturates rather than wrapping to an allowed one.
  EXPECT_TRUE(
      LoadFailsAt("<diagram name=\"&#" + Repeat("9", 40) + ";\"/>", "1:16", {"is to U+110000"}));
}

TEST_F(FuzzFindingsTest, AllowedReferencesAndCommentsStillLoad) {
  const std::string path =
      files_.Write("d.xml",
                   "<!-- &#0; in a comment is no reference -->\n"
                   "<diagram name=\"a&#x42;&#67;&#32;d\"><?pi &#1;?></diagram>");
  // (A &#9; would be read too, but a tab is no part of a name: output_names_test.cc.)
  EXPECT_EQ(Load(path).loaded.name, "aBC d");
}

TEST_F(FuzzFindingsTest, FigureLimitsAreCheckedBeforeTheRun) {
  // Each was accepted and then ran away in the renderer (rows, line width) or overflowed int
  // (row + row-span), or was refused only after the run (width).
  const std::string head = "<diagram>\n  <log><signal port=\"m.y\" as=\"w\"/></log>\n";
  EXPECT_TRUE(LoadFailsAt(head + "<figure file=\"f.png\" rows=\"2000000000\"><axes/></figure>"
                                 "</diagram>",
                          "3:1",
                          {"attribute 'rows' of <figure> must be at most 64, got 2000000000"}));
  EXPECT_TRUE(LoadFailsAt(head + "<figure file=\"f.png\" width=\"2000000000\"><axes/></figure>"
                                 "</diagram>",
                          "3:1", {"attribute 'width' of <figure> must be at most 16384"}));
  EXPECT_TRUE(LoadFailsAt(head + "<figure file=\"f.png\"><axes row=\"2147483647\" "
                                 "row-span=\"2147483647\"/></figure></diagram>",
                          "3:22", {"<axes> at row 2147483647", "does not fit the figure's 1x1"}));
  EXPECT_TRUE(LoadFailsAt(head + "<figure file=\"f.png\"><axes><line signal=\"w\" "
                                 "width=\"1e6\"/></axes></figure></diagram>",
                          "3:28",
                          {"attribute 'width' of <line> must be positive and at most 100 "
                           "(pixels), got '1e6'"}));
}

TEST(FuzzFindingsExpressionTest, ControlCharactersAreRejected) {
  // Expressions also come from --set, past the XML checks. muParser read "a\x01" as a.
  Scope scope;
  scope.Define("a", 2);
  EXPECT_TRUE(test_support::FailsAt([&] { EvaluateNumber("a\x01", scope, {"o"}, "parameter 'k'"); },
                                    "o",
                                    {"parameter 'k': control character U+0001 at position 1"}));
  EXPECT_TRUE(
      test_support::FailsAt([&] { EvaluateVector("1 2\x7f", scope, {"o"}, "parameter 'k'"); }, "o",
                            {"element 2 of 2: control character U+007F at position 1"}));
  EXPECT_EQ(EvaluateNumber("\ta +\r\n1", scope, {"o"}, "k"), 3);  // blanks stay blanks
}

}  // namespace
}  // namespace blocksim::loader_test
