#pragma once
// The figures of a sweep, drawn from its runs into DIR/figures/ (the study's output folder):
//
//   <index>_vs_<parameter>.png  each index group against the grid's parameter, one line per
//                               member; when the study's grids vary exactly one parameter, over
//                               two values or more (a geometric grid against its log10)
//   <index>_histogram.png       each index group's histogram per member, one row per grid
//                               point; when every grid point has several runs (samples or
//                               seeds) and there are at most kMaxHistogramPoints grid points
//   <signal>_envelope.png       each group of kept signals: min-max band, mean and mean +- std
//                               over the runs against time, one panel per signal
//
// <index> and <signal> name a group of names (name_groups.h) by its pattern's words: the group
// itae_nleso, itae_leso is "itae", itae_nleso_perturbed, itae_leso_perturbed is
// "itae_perturbed"; a name alone is itself. Characters other than letters, digits, '.', '-' and
// '_' become '_' ("nleso/sond.sigma" gives "nleso_sond.sigma"), and a name taken twice gets
// "_2", "_3" appended. Failed runs are left out, and every figure's title counts them.
// The study's marked values: the format has none, so no marker is drawn.

#include <string>
#include <vector>

#include "apps/sweep_record.h"
#include "core/study/study_definition.h"
#include "renderer/figure.h"

namespace blocksim {

// More grid points than this make a histogram too tall to read: the index against the
// parameter shows their spread instead.
inline constexpr int kMaxHistogramPoints = 6;

struct SweepFigure {
  std::string file{};  // the file name in figures/
  renderer::Figure figure{};
};

// The figures of `runs` (all of the study's, in index order; failed ones included, to count
// them), in the order above; none when no run finished.
std::vector<SweepFigure> SweepFigures(const StudyDefinition& study,
                                      const std::vector<RunRecord>& runs);

// Renders SweepFigures into directory/figures/ (created if needed), each file atomically, and
// removes the other PNG files there, so that none left by an earlier sweep of a changed study
// passes for this one's.
void WriteSweepFigures(const StudyDefinition& study, const std::vector<RunRecord>& runs,
                       const std::string& directory);

}  // namespace blocksim
