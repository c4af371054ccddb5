// Rendering speed: a 1600 x 1200 figure with four axes of two series each, of 1e5 points (a
// paper figure of a 10 s log at 1e-4 s) and of 1e6 points (a log of every step at 1e-5 s: 8e6
// points in the figure). Layout (decimation included) is also timed alone, and the PNG writer
// against libpng's default filtering.

#include <benchmark/benchmark.h>
#include <png.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/font.h"
#include "renderer/image.h"
#include "renderer/layout.h"
#include "renderer/render.h"

namespace {

using namespace blocksim::renderer;

Figure FourAxesFigure(int points) {
  Figure figure{.width = 1600, .height = 1200, .rows = 2, .cols = 2, .title = "Benchmark"};
  std::uint64_t state = 1;
  for (int a = 0; a < 4; ++a) {
    Axes& axes = figure.axes.emplace_back();
    axes.row = a / 2;
    axes.col = a % 2;
    axes.title = "Axes " + std::to_string(a);
    axes.x_label = "time (s)";
    axes.y_label = "signal";
    for (int s = 0; s < 2; ++s) {
      Series series{.label = "series " + std::to_string(s)};
      for (int i = 0; i < points; ++i) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        const double t = 10.0 * i / points;
        series.x.push_back(t);
        series.y.push_back(std::sin(t * (s + 1)) +
                           0.05 * static_cast<double>(state >> 40) / (1 << 24));
      }
      axes.series.push_back(std::move(series));
    }
  }
  figure.axes[1].insets.push_back({.x0 = 4, .x1 = 5, .y0 = -1.2, .y1 = 1.2});
  return figure;
}

void BM_LayoutFigure(benchmark::State& state) {
  const Figure figure = FourAxesFigure(static_cast<int>(state.range(0)));
  const Font font(DefaultFontPath());
  for (auto _ : state) benchmark::DoNotOptimize(LayoutFigure(figure, font));
}
BENCHMARK(BM_LayoutFigure)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_RenderImage(benchmark::State& state) {
  const Figure figure = FourAxesFigure(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(RenderImage(figure));
}
BENCHMARK(BM_RenderImage)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_RenderPng(benchmark::State& state) {
  const Figure figure = FourAxesFigure(static_cast<int>(state.range(0)));
  const std::string path =
      (std::filesystem::temp_directory_path() / "blocksim_bench_render.png").string();
  for (auto _ : state) RenderPng(figure, path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_RenderPng)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

std::string TempPng() {
  return (std::filesystem::temp_directory_path() / "blocksim_bench_png.png").string();
}

void CountFileBytes(benchmark::State& state, const std::string& path) {
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}

// The 1e5-point figure's pixels written by WritePng (every row Paeth-filtered).
void BM_WritePng(benchmark::State& state) {
  const Image image = RenderImage(FourAxesFigure(100000));
  const std::string path = TempPng();
  for (auto _ : state) WritePng(image, path);
  CountFileBytes(state, path);
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond);

// The baseline: the same pixels packed to RGB and written by libpng's simplified writer, whose
// default filtering tries all five filters on every row and keeps the best.
void BM_WritePngAllFilters(benchmark::State& state) {
  const Image image = RenderImage(FourAxesFigure(100000));
  const std::string path = TempPng();
  std::vector<std::uint8_t> rgb(image.rgba.size() / 4 * 3);
  for (auto _ : state) {
    for (std::size_t i = 0; i < rgb.size() / 3; ++i) {
      for (std::size_t channel = 0; channel < 3; ++channel) {
        rgb[3 * i + channel] = image.rgba[4 * i + channel];
      }
    }
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, path.c_str(), 0, rgb.data(), 0, nullptr)) {
      state.SkipWithError(png.message);
      png_image_free(&png);
      return;
    }
  }
  CountFileBytes(state, path);
}
BENCHMARK(BM_WritePngAllFilters)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
