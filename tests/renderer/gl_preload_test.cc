// A preload opens the graphics library on a thread of its own and leaves a context kept that has
// drawn on a canvas of the size given, which the first figure takes. A binary of its own, since
// whether the library is open is a property of the whole process.

#include "renderer/gl_preload.h"

#include <gtest/gtest.h>

#include "renderer/gl_context_pool.h"
#include "renderer/gl_library.h"
#include "renderer/render.h"
#include "renderer/theme.h"
#include "tests/support/mapped_libraries.h"

namespace blocksim::renderer {
namespace {

bool MesaMapped() { return test_support::LibraryMapped("libOSMesa"); }

TEST(GlPreload, OpensTheLibraryAndKeepsAContextForTheFirstFigure) {
  ASSERT_FALSE(GlLibraryLoaded());
  ASSERT_FALSE(MesaMapped());
  {
    GlPreload preload(200, 150);
    preload.Wait();
    EXPECT_TRUE(GlLibraryLoaded());
    EXPECT_TRUE(MesaMapped());
    EXPECT_EQ(GlContextsMade(), 1);
  }
  // The library stays open and its context kept: a later preload has nothing to do.
  { const GlPreload again(200, 150); }
  EXPECT_EQ(GlContextsMade(), 1);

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
  // Drawn on the preload's context.
  EXPECT_EQ(GlContextsMade(), 1);
}

}  // namespace
}  // namespace blocksim::renderer
