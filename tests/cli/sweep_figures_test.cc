#include "apps/sweep_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "apps/sweep_plots.h"
#include "core/study/study_runs.h"
#include "tests/support/scratch_dir.h"

namespace blocksim {
namespace {

// A run of `study` with two controllers' ITAE and ISU, and the speeds y_nleso, y_leso at
// t = 0, 1 when kept.
RunRecord MakeRun(const StudyDefinition& study, int k, double itae_nleso, double itae_leso) {
  RunRecord run;
  run.point = StudyRun(study, k);
  run.indices = {{"itae_nleso", itae_nleso},
                 {"itae_leso", itae_leso},
                 {"isu_nleso", 10 + k},
                 {"isu_leso", 20 + k}};
  if (!study.keep.signals.empty()) {
    run.signals = SignalLog({"y_nleso", "y_leso"});
    const double start[] = {0.0, 0.0};
    const double end[] = {1.0 + 0.01 * k, 1.0 - 0.01 * k};
    run.signals.Append(0, start);
    run.signals.Append(1, end);
  }
  return run;
}

StudyDefinition GridStudy(std::vector<double> values) {
  StudyDefinition study;
  study.name = "sweep";
  study.diagram = "d.xml";
  study.grids.push_back({.parameters = {{.name = "nleso/eso.w0", .values = std::move(values)}}});
  return study;
}

StudyDefinition SampleStudy(int count) {
  StudyDefinition study;
  study.name = "mc";
  study.diagram = "d.xml";
  study.samples = Samples{.count = count,
                          .parameters = {{.name = "J", .distribution = UniformDistribution{1, 2}}}};
  study.keep.signals = {"y_nleso", "y_leso"};
  return study;
}

std::vector<std::string> Files(const std::vector<SweepFigure>& figures) {
  std::vector<std::string> files;
  for (const SweepFigure& figure : figures) files.push_back(figure.file);
  return files;
}

TEST(SweepFiguresTest, GeometricValuesAreALogspace) {
  EXPECT_TRUE(IsGeometric({10, 20, 40}));
  EXPECT_TRUE(IsGeometric({3.5, 35, 350}));
  EXPECT_FALSE(IsGeometric({10, 20}));  // two values are any spacing
  EXPECT_FALSE(IsGeometric({10, 20, 30}));
  EXPECT_FALSE(IsGeometric({-1, -2, -4}));
  EXPECT_FALSE(IsGeometric({5, 5, 5}));
}

TEST(SweepFiguresTest, AGridOverOneParameterPlotsEachIndexAgainstIt) {
  const StudyDefinition study = GridStudy({10, 20, 40});
  std::vector<RunRecord> runs = {MakeRun(study, 0, 1, 2), MakeRun(study, 1, 0.5, 3),
                                 MakeRun(study, 2, 0, 0)};
  runs[2].error = "diverged";
  const std::vector<SweepFigure> figures = SweepFigures(study, runs);
  EXPECT_EQ(Files(figures),
            (std::vector<std::string>{"itae_vs_nleso_eso.w0.png", "isu_vs_nleso_eso.w0.png"}));
  const renderer::Figure& itae = figures[0].figure;
  EXPECT_EQ(itae.title, "sweep: 2 of 3 runs (1 failed, left out)");
  ASSERT_EQ(itae.axes.size(), 1u);
  const renderer::Axes& axes = itae.axes[0];
  EXPECT_EQ(axes.title, "ITAE against nleso/eso.w0");
  EXPECT_EQ(axes.x_label, "log10(nleso/eso.w0)");
  ASSERT_EQ(axes.series.size(), 2u);  // one run per point: means only
  EXPECT_EQ(axes.series[0].label, "nleso");
  EXPECT_EQ(axes.series[1].label, "leso");
  EXPECT_DOUBLE_EQ(axes.series[0].x[1], std::log10(20.0));
  EXPECT_EQ(axes.series[0].y[0], 1);
  EXPECT_EQ(axes.series[1].y[1], 3);
  EXPECT_TRUE(std::isnan(axes.series[0].y[2]));  // the failed run leaves a gap
}

TEST(SweepFiguresTest, ALinearGridKeepsItsValues) {
  const StudyDefinition study = GridStudy({10, 20, 30});
  const std::vector<RunRecord> runs = {MakeRun(study, 0, 1, 2), MakeRun(study, 1, 1, 2),
                                       MakeRun(study, 2, 1, 2)};
  const std::vector<SweepFigure> figures = SweepFigures(study, runs);
  EXPECT_EQ(figures[0].figure.title, "sweep: 3 runs");
  const renderer::Axes& axes = figures[0].figure.axes[0];
  EXPECT_EQ(axes.x_label, "nleso/eso.w0");
  EXPECT_EQ(axes.series[0].x, (std::vector<double>{10, 20, 30}));
}

TEST(SweepFiguresTest, SeveralRunsPerPointAddTheirMinAndMax) {
  StudyDefinition study = GridStudy({1, 2});
  study.seeds = Seeds{.count = 2, .parameters = {"noise_seed"}};
  const std::vector<RunRecord> runs = {MakeRun(study, 0, 1, 5), MakeRun(study, 1, 3, 5),
                                       MakeRun(study, 2, 2, 5), MakeRun(study, 3, 2, 5)};
  const std::vector<SweepFigure> figures = SweepFigures(study, runs);
  EXPECT_EQ(Files(figures),
            (std::vector<std::string>{"itae_vs_nleso_eso.w0.png", "isu_vs_nleso_eso.w0.png",
                                      "itae_histogram.png", "isu_histogram.png"}));
  const renderer::Axes& axes = figures[0].figure.axes[0];
  ASSERT_EQ(axes.series.size(), 6u);  // per controller: mean, min, max
  EXPECT_EQ(axes.series[0].y, (std::vector<double>{2, 2}));
  EXPECT_EQ(axes.series[1].y, (std::vector<double>{1, 2}));
  EXPECT_EQ(axes.series[2].y, (std::vector<double>{3, 2}));
  EXPECT_EQ(axes.series[1].dash, renderer::DashStyle::kDashed);
  // Histograms: one row per grid point, one column per controller.
  const renderer::Figure& histogram = figures[2].figure;
  EXPECT_EQ(histogram.rows, 2);
  EXPECT_EQ(histogram.cols, 2);
  EXPECT_EQ(histogram.axes[0].title, "nleso/eso.w0 = 1, nleso: mean 2, std 1.414, n = 2");
  EXPECT_EQ(histogram.axes[1].title, "nleso/eso.w0 = 1, leso: all 2 equal 5");
}

TEST(SweepFiguresTest, SamplesGiveHistogramsAndKeptSignalsEnvelopes) {
  const StudyDefinition study = SampleStudy(4);
  std::vector<RunRecord> runs;
  for (int k = 0; k < 4; ++k) runs.push_back(MakeRun(study, k, 0.3 + 0.01 * k, 2 - 0.1 * k));
  const std::vector<SweepFigure> figures = SweepFigures(study, runs);
  EXPECT_EQ(Files(figures), (std::vector<std::string>{"itae_histogram.png", "isu_histogram.png",
                                                      "y_envelope.png"}));
  const renderer::Axes& nleso = figures[0].figure.axes[0];
  EXPECT_EQ(nleso.title, "nleso: mean 0.315, std 0.01291, n = 4");
  EXPECT_EQ(nleso.x_label, "ITAE");
  // The filled bins and their outline, which starts and ends on the axis.
  ASSERT_EQ(nleso.series.size(), 2u);
  EXPECT_EQ(nleso.series[1].y.front(), 0);
  EXPECT_EQ(nleso.series[1].y.back(), 0);
  EXPECT_DOUBLE_EQ(nleso.series[1].x.front(), 0.3);
  EXPECT_DOUBLE_EQ(nleso.series[1].x.back(), 0.33);

  const renderer::Figure& envelope = figures[2].figure;
  ASSERT_EQ(envelope.axes.size(), 2u);
  EXPECT_EQ(envelope.axes[1].title, "y_leso over 4 runs");
  // Both panels on the limits of all the data (0 to 1.03), widened by 5 %.
  EXPECT_DOUBLE_EQ(*envelope.axes[0].y_range.min, -0.05 * 1.03);
  EXPECT_DOUBLE_EQ(*envelope.axes[1].y_range.max, 1.03 * 1.05);
  const renderer::Series& mean = envelope.axes[0].series[1];
  EXPECT_EQ(mean.label, "mean");
  EXPECT_DOUBLE_EQ(mean.y[1], 1.015);
}

TEST(SweepFiguresTest, NoFinishedRunNoFigures) {
  const StudyDefinition study = SampleStudy(2);
  std::vector<RunRecord> runs = {MakeRun(study, 0, 1, 1), MakeRun(study, 1, 1, 1)};
  for (RunRecord& run : runs) run.error = "failed";
  EXPECT_TRUE(SweepFigures(study, runs).empty());
}

TEST(SweepFiguresTest, WritesThePngsAndRemovesStaleOnes) {
  const test_support::ScratchDir dir;
  const std::string stale = dir.Write("figures/old_histogram.png", "not a figure");
  const std::string notes = dir.Write("figures/notes.txt", "kept");
  const StudyDefinition study = SampleStudy(5);
  std::vector<RunRecord> runs;
  for (int k = 0; k < 5; ++k) runs.push_back(MakeRun(study, k, 0.3 + 0.01 * k, 2 - 0.1 * k));
  WriteSweepFigures(study, runs, dir.path());
  for (const std::string file : {"itae_histogram.png", "isu_histogram.png", "y_envelope.png"}) {
    const std::filesystem::path path = std::filesystem::path(dir.path()) / "figures" / file;
    ASSERT_TRUE(std::filesystem::exists(path)) << file;
    std::ifstream png(path, std::ios::binary);
    char magic[4] = {};
    png.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  }
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(notes));
}

}  // namespace
}  // namespace blocksim
