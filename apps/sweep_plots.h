#pragma once
// The three kinds of figure drawn of a study's runs, as renderer figures (sweep_figures.h picks
// which to draw). Each takes the runs that finished and a figure title, and draws one group of
// names (name_groups.h), one colour per member of the group, the same in every figure.

#include <string>
#include <vector>

#include "apps/name_groups.h"
#include "apps/sweep_record.h"
#include "core/study/study_definition.h"
#include "renderer/figure.h"

namespace blocksim {

// Whether grid values are geometric (3 or more positive values with one ratio, to 1e-9): a
// logspace grid, or a list written as one. The study keeps the values, not how they were
// written, so this is how a sweep figure knows to take a logarithmic axis.
bool IsGeometric(const std::vector<double>& values);

// An index group against the grid's one parameter, whose values the runs' grid points index:
// at each grid point the mean over its runs, and dashed lines at their min and max when a point
// has several runs. A geometric grid is plotted against log10 of the parameter (the renderer has
// no logarithmic axis), and the axis says so.
renderer::Figure IndexSweepFigure(const NameGroup& group, const GridParameter& parameter,
                                  const std::vector<const RunRecord*>& runs,
                                  const std::string& title);

// "omega0 = 35, T_ext = 2": the values of the point's grid parameters, for a panel title.
std::string GridPointLabel(const StudyDefinition& study, const RunPoint& point);

// The runs of one grid point, and the point's values for a panel title ("" for a single point).
struct GridPointRuns {
  std::string label{};
  std::vector<const RunRecord*> runs{};
};

// One row of panels per grid point, one panel per member: the histogram of the member's finite
// values (histogram.h), filled and outlined, titled with their mean, std and count. A member
// whose values are all equal is one vertical line at that value.
renderer::Figure IndexHistogramFigure(const NameGroup& group,
                                      const std::vector<GridPointRuns>& points,
                                      const std::string& title);

// One panel per member (kept signal) against time, all on the same y limits: the band from the
// runs' minimum to their maximum, the mean, and dashed lines at the mean plus and minus the
// standard deviation (envelope.h).
renderer::Figure EnvelopeFigure(const NameGroup& group, const std::vector<const RunRecord*>& runs,
                                const std::string& title);

}  // namespace blocksim
