// Writes a 2x2 example figure: two step responses, a speed signal with a sharp dip of -139.6 and
// a close-up of it, a long noisy control signal and a small-valued error signal.
//   blocksim_render_demo [output.png]   (default /tmp/renderer_demo.png)

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "renderer/render.h"

namespace {

using blocksim::renderer::Axes;
using blocksim::renderer::DashStyle;
using blocksim::renderer::Figure;
using blocksim::renderer::Inset;
using blocksim::renderer::Series;

std::vector<double> Linspace(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + (hi - lo) * i / (n - 1);
  return v;
}

// Unit step response of a second-order system with natural frequency wn and damping zeta < 1.
std::vector<double> StepResponse(const std::vector<double>& t, double wn, double zeta) {
  std::vector<double> y;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  for (double ti : t) {
    y.push_back(1 -
                std::exp(-zeta * wn * ti) *
                    (std::cos(wd * ti) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * ti)));
  }
  return y;
}

// A deterministic pseudo-random sequence in [-1, 1] (a linear congruential generator).
double Noise(std::uint64_t& state) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(state >> 11) / static_cast<double>(1ULL << 52) - 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "/tmp/renderer_demo.png";
  Figure figure{.width = 1600,
                .height = 1200,
                .rows = 2,
                .cols = 2,
                .title = "Renderer demo: synthetic signals"};

  const std::vector<double> t = Linspace(0, 2, 2001);
  Axes& steps = figure.axes.emplace_back();
  steps.title = "Two damped step responses";
  steps.x_label = "time (s)";
  steps.y_label = "speed (rad/s)";
  steps.series.push_back({.x = t, .y = StepResponse(t, 12, 0.7), .label = "fast, well damped"});
  steps.series.push_back({.x = t, .y = StepResponse(t, 9, 0.35), .label = "slow, lightly damped"});
  steps.series.push_back({.x = {0, 2},
                          .y = {1, 1},
                          .label = "reference",
                          .color = "black",
                          .width = 1.2,
                          .dash = DashStyle::kDashed});

  const std::vector<double> long_t = Linspace(0, 10, 100000);
  // A load step at t = 5 s: a fast dip and a slower recovery, scaled to a peak of -139.6.
  std::vector<double> speed;
  for (double ti : long_t) {
    const double s = ti - 5;
    speed.push_back(s >= 0 ? -std::exp(-s / 0.01) * (1 - std::exp(-s / 0.001)) : 0);
  }
  const double deepest = *std::min_element(speed.begin(), speed.end());
  for (double& v : speed) v *= 139.6 / -deepest;
  Axes& peak = figure.axes.emplace_back();
  peak.col = 1;
  peak.title = "A sharp dip at t = 5 s";
  peak.x_label = "time (s)";
  peak.y_label = "speed error (rad/s)";
  peak.series.push_back({.x = long_t, .y = speed, .label = "signal", .color = "tab:orange"});
  peak.insets.push_back(Inset{.x0 = 4.98, .x1 = 5.08, .y0 = -150, .y1 = 10});

  std::uint64_t state = 42;
  std::vector<double> control;
  for (double ti : long_t) control.push_back(2 * std::tanh(3 * ti) + 0.3 * Noise(state));
  Axes& u = figure.axes.emplace_back();
  u.row = 1;
  u.title = "A noisy signal, 1e5 samples";
  u.x_label = "time (s)";
  u.y_label = "voltage (V)";
  u.series.push_back({.x = long_t, .y = control, .label = "u", .width = 1.0});

  std::vector<double> small;
  for (double ti : t) small.push_back(2e-6 + 1e-6 * std::exp(-ti) * std::cos(8 * ti));
  Axes& err = figure.axes.emplace_back();
  err.row = 1;
  err.col = 1;
  err.title = "Micro-scale values and dash styles";
  err.x_label = "time (s)";
  err.y_label = "error (rad)";
  err.series.push_back({.x = t, .y = small, .label = "dotted", .dash = DashStyle::kDotted});
  std::vector<double> shifted = small;
  for (double& v : shifted) v += 0.4e-6;
  err.series.push_back({.x = t, .y = shifted, .label = "dash-dot", .dash = DashStyle::kDashDot});

  try {
    blocksim::renderer::RenderPng(figure, path);
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << path << "\n";
  return 0;
}
