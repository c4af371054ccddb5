#include "apps/progress_bar.h"

#include <gtest/gtest.h>

#include <sstream>

namespace blocksim {
namespace {

TEST(ProgressBarTest, DrawsTheFractionOfSimulatedTime) {
  std::ostringstream out;
  ProgressBar bar(out, "d", 2, 12);
  bar.Update(7);  // (7 - 2) / (12 - 2) = 50 %: 15 of 30 cells
  EXPECT_EQ(out.str(),
            "\rd [" + std::string(15, '#') + std::string(15, '-') + "]  50%  t = 7 s of 12 s");
}

TEST(ProgressBarTest, RedrawsOnlyWhenThePercentageChanges) {
  std::ostringstream out;
  ProgressBar bar(out, "d", 0, 10);
  bar.Update(5);
  const std::string once = out.str();
  bar.Update(5.0001);  // still 50 %
  EXPECT_EQ(out.str(), once);
  bar.Update(10);
  EXPECT_NE(out.str().find("100%"), std::string::npos);
}

TEST(ProgressBarTest, ClearErasesTheLine) {
  std::ostringstream out;
  {
    ProgressBar bar(out, "d", 0, 1);
    bar.Update(0.25);
  }
  const std::string text = out.str();
  const size_t width = text.find('\r', 1) - 1;  // the drawn line
  EXPECT_EQ(text.substr(width + 1), "\r" + std::string(width, ' ') + "\r");
}

}  // namespace
}  // namespace blocksim
