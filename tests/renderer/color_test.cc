#include "renderer/color.h"

#include <gtest/gtest.h>

namespace blocksim::renderer {
namespace {

TEST(ColorTest, ParsesHexColours) {
  EXPECT_EQ(ParseColor("#1f77b4"), (Color{0x1f, 0x77, 0xb4, 255}));
  EXPECT_EQ(ParseColor("#FF000080"), (Color{255, 0, 0, 0x80}));
}

TEST(ColorTest, ParsesTab10AndPlainNames) {
  EXPECT_EQ(ParseColor("tab:orange"), (Color{0xff, 0x7f, 0x0e}));
  EXPECT_EQ(ParseColor("tab:grey"), ParseColor("tab:gray"));
  EXPECT_EQ(ParseColor("black"), (Color{0, 0, 0}));
}

TEST(ColorTest, RejectsAnythingElse) {
  for (const char* text : {"", "#12345", "#12345g", "#+12345", "tab:teal", "Black", "1f77b4"}) {
    EXPECT_FALSE(ParseColor(text).has_value()) << text;
  }
}

TEST(ColorTest, Tab10IsMatplotlibsCycle) {
  ASSERT_EQ(Tab10().size(), 10u);
  EXPECT_EQ(Tab10()[0], (Color{0x1f, 0x77, 0xb4}));  // tab:blue comes first
  EXPECT_EQ(Tab10()[9], (Color{0x17, 0xbe, 0xcf}));  // tab:cyan last
}

}  // namespace
}  // namespace blocksim::renderer
