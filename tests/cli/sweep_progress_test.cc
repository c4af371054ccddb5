#include "apps/sweep_progress.h"

#include <gtest/gtest.h>

#include <sstream>

namespace blocksim {
namespace {

TEST(SweepProgressTest, DrawsRunsDoneFailuresAndTimeLeft) {
  std::ostringstream out;
  SweepProgress progress(out, "s", 4);
  progress.Update(1, 1);  // the first draw is never held back
  const std::string line = out.str();
  EXPECT_EQ(
      line.rfind("\rs [" + std::string(7, '#') + std::string(23, '-') + "]  1/4 runs, 1 failed, ",
                 0),
      0u)
      << line;
  EXPECT_EQ(line.substr(line.size() - 5), " left");
}

TEST(SweepProgressTest, HoldsBackRedrawsButNotTheLast) {
  std::ostringstream out;
  SweepProgress progress(out, "s", 3);
  progress.Update(1, 0);
  const std::string once = out.str();
  progress.Update(2, 0);  // within 0.1 s of the first
  EXPECT_EQ(out.str(), once);
  progress.Update(3, 0);
  EXPECT_NE(out.str().find("3/3 runs, 0 failed, 0:00 left"), std::string::npos) << out.str();
}

TEST(SweepProgressTest, FormatsDurations) {
  EXPECT_EQ(FormatDuration(0.4), "0:00");
  EXPECT_EQ(FormatDuration(42), "0:42");
  EXPECT_EQ(FormatDuration(725), "12:05");
  EXPECT_EQ(FormatDuration(3723), "1:02:03");
}

}  // namespace
}  // namespace blocksim
