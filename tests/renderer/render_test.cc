#include "renderer/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "renderer/font.h"
#include "renderer/gl_canvas.h"
#include "renderer/layout.h"
#include "tests/renderer/png_reader.h"
#include "tests/support/scratch_dir.h"

namespace blocksim::renderer {
namespace {

namespace fs = std::filesystem;

bool IsDark(const Color& c) { return c.r < 100 && c.g < 100 && c.b < 100; }
bool IsWhite(const Color& c) { return c.r == 255 && c.g == 255 && c.b == 255; }
bool IsRed(const Color& c) { return c.r > 200 && c.g < 120 && c.b < 120; }

class RenderTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return scratch_.path() + "/" + name; }

  test_support::ScratchDir scratch_;
};

// One axes with fixed limits [0, 1] x [0, 1], no grid, no legend.
Figure UnitSquare(std::vector<Series> series) {
  Figure figure{.width = 400, .height = 300};
  figure.axes.push_back({.x_range = {.min = 0, .max = 1},
                         .y_range = {.min = 0, .max = 1},
                         .grid = false,
                         .legend = LegendLocation::kNone,
                         .series = std::move(series)});
  return figure;
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(RenderTest, HorizontalLineLandsOnItsRow) {
  const Figure figure =
      UnitSquare({{.x = {0, 1}, .y = {0.5, 0.5}, .color = "#ff0000", .width = 2}});
  RenderPng(figure, Path("line.png"));
  const Image image = testing::ReadPng(Path("line.png"));
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 300);
  // Find the frame in the middle column: the top and bottom spines are the outermost dark rows,
  // and y = 0 and y = 1 sit on their pixel centres.
  const int x = image.width / 2;
  int top = -1, bottom = -1;
  for (int y = 0; y < image.height; ++y) {
    if (IsDark(image.At(x, y))) {
      if (top < 0) top = y;
      bottom = y;
    }
  }
  ASSERT_GT(bottom - top, 100);
  // The red line's row: the redness-weighted centre of the column.
  double weight = 0, sum = 0;
  for (int y = top + 1; y < bottom; ++y) {
    const double redness = (255.0 - image.At(x, y).g) / 255.0;
    weight += redness;
    sum += redness * (y + 0.5);
  }
  ASSERT_GT(weight, 1.5);  // a 2 px line
  EXPECT_NEAR(sum / weight, (top + 0.5 + bottom + 0.5) / 2, 1.0);
}

TEST_F(RenderTest, SeriesColourCoversItsPixels) {
  // A 6 px wide tab:green line: its core is four pixels of exactly that colour.
  const Figure figure =
      UnitSquare({{.x = {0, 1}, .y = {0.3, 0.7}, .color = "tab:green", .width = 6}});
  const Image image = RenderImage(figure);
  const Color green = *ParseColor("tab:green");
  int exact = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) exact += image.At(x, y) == green;
  }
  // The plot is about 330 px wide: a diagonal run of at least 4 exact pixels per column.
  EXPECT_GT(exact, 4 * 250);
  const FigureLayout layout = LayoutFigure(figure, Font(DefaultFontPath()));
  const PanelLayout& panel = layout.axes[0].main;
  const Point middle{panel.x.ToPixel(0.5), panel.y.ToPixel(0.5)};
  EXPECT_EQ(image.At(static_cast<int>(middle.x), static_cast<int>(middle.y)), green);
}

TEST_F(RenderTest, AntiAliasedEdgesBlendToWhite) {
  const Image image =
      RenderImage(UnitSquare({{.x = {0, 1}, .y = {0.2, 0.9}, .color = "#000000", .width = 1.5}}));
  // Some pixels are neither white nor black: the edges are smoothed.
  int grey = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Color c = image.At(x, y);
      grey += c.r == c.g && c.g == c.b && c.r > 30 && c.r < 225;
    }
  }
  EXPECT_GT(grey, 200);
}

void ExpectTextInItsBox(const TextItem& text) {
  const Font font(DefaultFontPath());
  GlCanvas canvas(200, 200, font, {255, 255, 255});
  canvas.DrawText(text, {0, 0, 0});
  const Image image = canvas.Finish();
  const Rect box = text.Bounds(font).Inflated(1);  // the pen is rounded to whole pixels
  int dark_inside = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const bool inside = box.Contains({x + 0.5, y + 0.5});
      if (inside) {
        dark_inside += IsDark(image.At(x, y));
      } else {
        EXPECT_TRUE(IsWhite(image.At(x, y))) << "ink outside the box at " << x << ", " << y;
      }
    }
  }
  EXPECT_GT(dark_inside, 50);
}

TEST(TextRenderTest, HorizontalTextStaysInItsBox) {
  ExpectTextInItsBox({"Speed (rad/s)", 18, {100, 100}, HAlign::kCenter, VAlign::kCenter});
}

TEST(TextRenderTest, RotatedTextStaysInItsBox) {
  const TextItem text{"Speed (rad/s)", 18, {100, 100}, HAlign::kCenter, VAlign::kBaseline, true};
  const Rect box = text.Bounds(Font(DefaultFontPath()));
  EXPECT_GT(box.height(), 3 * box.width());  // upright: taller than wide
  ExpectTextInItsBox(text);
}

TEST_F(RenderTest, InsetShowsTheZoomedData) {
  // A narrow red peak of height 1 at x = 0.5, 0.004 wide, drawn 1 px wide: the inset zooms
  // [0.49, 0.51] x [0, 1.1] into the upper left corner.
  std::vector<double> x, y;
  for (int i = 0; i <= 10000; ++i) {
    x.push_back(i / 10000.0);
    y.push_back(std::exp(-std::pow((x.back() - 0.5) / 0.002, 2)));
  }
  Figure figure = UnitSquare({{.x = x, .y = y, .color = "#ff0000", .width = 1}});
  figure.width = 800;
  figure.height = 600;
  figure.axes[0].y_range = {.min = 0, .max = 1.2};
  figure.axes[0].insets.push_back(
      {.x0 = 0.49, .x1 = 0.51, .y0 = 0, .y1 = 1.1, .location = InsetLocation::kUpperLeft});
  const Image image = RenderImage(figure);
  const FigureLayout layout = LayoutFigure(figure, Font(DefaultFontPath()));
  const PanelLayout& inset = layout.axes[0].insets.at(0).panel;
  // Where the inset puts samples of the curve, the image is red (within a pixel).
  for (double xv : {0.497, 0.4985, 0.5, 0.5015, 0.503}) {
    const double yv = std::exp(-std::pow((xv - 0.5) / 0.002, 2));
    const int px = static_cast<int>(inset.x.ToPixel(xv));
    const int py = static_cast<int>(inset.y.ToPixel(yv));
    bool red = false;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) red = red || IsRed(image.At(px + dx, py + dy));
    }
    EXPECT_TRUE(red) << "no curve at x = " << xv;
  }
  // The zoom shows the peak 0.004 wide as about 0.004 / 0.02 of the inset: far more than the
  // few pixels it takes in the main plot.
  const double half_width_px = inset.x.ToPixel(0.502) - inset.x.ToPixel(0.5);
  EXPECT_GT(half_width_px, 10);
  // Outside the curve the inset is white or grid.
  const int cx = static_cast<int>(inset.x.ToPixel(0.492));
  const int cy = static_cast<int>(inset.y.ToPixel(0.8));
  EXPECT_FALSE(IsRed(image.At(cx, cy)));
}

TEST_F(RenderTest, SameFigureSameBytes) {
  Figure figure = UnitSquare({{.x = {0, 0.3, 1}, .y = {0, 0.9, 0.4}, .label = "a"}});
  figure.axes[0].title = "Deterministic";
  figure.axes[0].legend = LegendLocation::kBest;
  figure.axes[0].insets.push_back({.x0 = 0.2, .x1 = 0.4, .y0 = 0.7, .y1 = 1});
  RenderPng(figure, Path("a.png"));
  RenderPng(figure, Path("b.png"));
  const std::string a = Bytes(Path("a.png"));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, Bytes(Path("b.png")));
  // The file holds what RenderImage returns.
  EXPECT_EQ(testing::ReadPng(Path("a.png")).rgba, RenderImage(figure).rgba);
  // Only the two PNGs: no temporary file left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch_.path()), fs::directory_iterator{}), 2);
}

// The PNG's rows are the image's RGB, its alpha dropped: the file holds the pixels exactly.
TEST_F(RenderTest, WritePngKeepsEveryPixel) {
  const Image image = RenderImage(UnitSquare({{.x = {0, 0.5, 1}, .y = {1, 0, 1}}}));
  WritePng(image, Path("copy.png"));
  EXPECT_EQ(testing::ReadPng(Path("copy.png")).rgba, image.rgba);
}

// A device that takes no byte fails the write: the error names the file and the system's reason.
TEST_F(RenderTest, FullDeviceIsAnErrorWithTheReason) {
  const Image image = RenderImage(UnitSquare({{.x = {0, 1}, .y = {0, 1}}}));
  try {
    WritePng(image, "/dev/full");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.origin().where, "/dev/full");
    EXPECT_EQ(error.message(), "cannot write PNG: Write Error: No space left on device");
  }
}

TEST_F(RenderTest, UnwritablePathIsAnError) {
  const Figure figure = UnitSquare({{.x = {0, 1}, .y = {0, 1}}});
  EXPECT_THROW(RenderPng(figure, Path("no/such/dir/x.png")), Error);
}

TEST_F(RenderTest, MissingFontIsAnError) {
  const Figure figure = UnitSquare({{.x = {0, 1}, .y = {0, 1}}});
  EXPECT_THROW(RenderImage(figure, {.font_path = Path("missing.ttf")}), Error);
}

}  // namespace
}  // namespace blocksim::renderer
