// A preload opens the graphics library on a thread of its own, and the first figure draws with
// it. A binary of its own, since whether the library is open is a property of the whole process.

#include "renderer/gl_preload.h"

#include <gtest/gtest.h>

#include "renderer/gl_library.h"
#include "renderer/render.h"
#include "renderer/theme.h"
#include "tests/support/mapped_libraries.h"

namespace blocksim::renderer {
namespace {

bool MesaMapped() { return test_support::LibraryMapped("libOSMesa"); }

TEST(GlPreload, OpensTheLibraryForTheFirstFigure) {
  ASSERT_FALSE(GlLibraryLoaded());
  ASSERT_FALSE(MesaMapped());
  { const GlPreload preload; }  // its destruction waits for the opening
  EXPECT_TRUE(GlLibraryLoaded());
  EXPECT_TRUE(MesaMapped());
  // The library stays open: a later preload has nothing to do.
  { const GlPreload again; }

  Figure figure{.width = 200, .height = 150};
  figure.axes.push_back({.series = {{.x = {0, 1}, .y = {0, 1}}}});
  const Image image = RenderImage(figure);
  ASSERT_EQ(image.width, 200);
  ASSERT_EQ(image.height, 150);
  // The top-left pixel is the figure's background, outside every axes.
  const Color background = Theme().background;
  EXPECT_EQ(image.rgba[0], background.r);
  EXPECT_EQ(image.rgba[1], background.g);
  EXPECT_EQ(image.rgba[2], background.b);
}

}  // namespace
}  // namespace blocksim::renderer
