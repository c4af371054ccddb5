#pragma once
// Turns a diagram's figure description (FigureSpec) and recorded data into the renderer's plain
// Figure (renderer::RenderPng draws and writes it). Lines name columns (a run's logged signals, or
// a CSV file's columns); every line shares the x values (time, for a run).

#include <functional>
#include <string>
#include <vector>

#include "core/loader/loaded_diagram.h"
#include "core/signal_log.h"
#include "renderer/figure.h"

namespace blocksim {

// Throws Error at the line's origin for a line whose signal is not in `columns`, so a typo is
// reported before a long run rather than after it.
void CheckFigureSignals(const std::vector<FigureSpec>& figures,
                        const std::vector<std::string>& columns);

// Lays each figure out with stand-in data (every line a segment over [start, stop]) and throws
// FigureError for what the renderer would refuse whatever the data: above all a figure too small
// for its titles, labels and grid, so that it is reported before a run rather than after it.
// Tick labels come from the data, so a layout may still fail on a run's own extreme values.
void CheckFigureLayouts(const std::vector<FigureSpec>& figures, double start, double stop);

// `column(name)` returns the values of a column that CheckFigureSignals accepted. Throws Error
// at the axes for a legend or inset corner the renderer cannot place.
renderer::Figure BuildFigure(const FigureSpec& spec, const std::vector<double>& x,
                             const std::function<std::vector<double>(const std::string&)>& column);
// x is the log's time.
renderer::Figure BuildFigure(const FigureSpec& spec, const SignalLog& log);

}  // namespace blocksim
