#include "tests/docs/output_match.h"

#include <gtest/gtest.h>

namespace blocksim::docs_test {
namespace {

TEST(OutputMatches, ComparesLineByLine) {
  EXPECT_TRUE(OutputMatches("a: ok\n", "a: ok\n", ""));
  EXPECT_TRUE(OutputMatches("a: ok\n", "a: ok  \n\n", ""));  // trailing blanks do not count
  EXPECT_FALSE(OutputMatches("a: ok\n", "a: failed\n", ""));
  EXPECT_FALSE(OutputMatches("a: ok\n", "a: ok\nb: ok\n", ""));
  EXPECT_FALSE(OutputMatches("a (1.5)\n", "a (1x5)\n", ""));  // the doc's text is literal
}

TEST(OutputMatches, AcceptsWhatVariesWhereTheDocShowsIt) {
  const std::string varies = "[0-9.]+ s ->";
  EXPECT_TRUE(OutputMatches("f: 10 steps, 1.21 s -> out\n", "f: 10 steps, 3.8 s -> out\n", varies));
  // Only where the doc shows a varying part: the step count must agree.
  EXPECT_FALSE(
      OutputMatches("f: 10 steps, 1.21 s -> out\n", "f: 11 steps, 1.21 s -> out\n", varies));
}

TEST(OutputMatches, ThreeDotsStandForAnyLines) {
  EXPECT_TRUE(OutputMatches("first\n...\nlast\n", "first\nx\ny\nlast\n", ""));
  EXPECT_TRUE(OutputMatches("first\n...\nlast\n", "first\nlast\n", ""));
  EXPECT_FALSE(OutputMatches("first\n...\nlast\n", "first\nx\n", ""));
}

}  // namespace
}  // namespace blocksim::docs_test
