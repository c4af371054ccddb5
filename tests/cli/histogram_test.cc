#include "apps/histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace blocksim {
namespace {

TEST(HistogramTest, FreedmanDiaconisBins) {
  // 1..8: quartiles 2.75 and 6.25 (type 7), IQR 3.5, width 2 * 3.5 / 8^(1/3) = 3.5 over a range
  // of 7: two bins, [1, 4.5) holding 1..4 and [4.5, 8] holding 5..8.
  const std::vector<double> values = {8, 1, 7, 2, 6, 3, 5, 4};
  EXPECT_EQ(BinCount(values), 2);
  const Histogram histogram = MakeHistogram(values);
  EXPECT_EQ(histogram.edges, (std::vector<double>{1, 4.5, 8}));
  EXPECT_EQ(histogram.counts, (std::vector<int>{4, 4}));
}

TEST(HistogramTest, SquareRootWhenTheQuartilesAreEqual) {
  // Nine zeros and a 5: IQR 0, so ceil(sqrt(10)) = 4 bins of width 1.25.
  std::vector<double> values(9, 0.0);
  values.push_back(5);
  const Histogram histogram = MakeHistogram(values);
  EXPECT_EQ(histogram.edges, (std::vector<double>{0, 1.25, 2.5, 3.75, 5}));
  EXPECT_EQ(histogram.counts, (std::vector<int>{9, 0, 0, 1}));
}

TEST(HistogramTest, EqualValuesMakeOneBin) {
  const Histogram histogram = MakeHistogram({2, 2, 2});
  EXPECT_EQ(histogram.edges, (std::vector<double>{2, 2}));
  EXPECT_EQ(histogram.counts, (std::vector<int>{3}));
  EXPECT_EQ(BinCount({}), 1);
  EXPECT_TRUE(MakeHistogram({}).counts.empty());
}

TEST(HistogramTest, AFarOutlierDoesNotShredThePlot) {
  std::vector<double> values(1000);
  std::iota(values.begin(), values.end(), 0.0);
  values.push_back(1e9);  // FD would take about 1e7 bins of width 100
  EXPECT_EQ(BinCount(values), kMaxBins);
  const Histogram histogram = MakeHistogram(values);
  EXPECT_EQ(histogram.counts.front(), 1000);
  EXPECT_EQ(histogram.counts.back(), 1);
}

TEST(HistogramTest, EveryValueIsCountedOnce) {
  std::vector<double> values;
  for (int i = 0; i < 257; ++i) values.push_back(std::sin(i * 0.7) * std::exp(0.01 * i));
  const Histogram histogram = MakeHistogram(values);
  EXPECT_EQ(histogram.edges.size(), histogram.counts.size() + 1);
  EXPECT_EQ(std::accumulate(histogram.counts.begin(), histogram.counts.end(), 0), 257);
  EXPECT_EQ(histogram.edges.front(), *std::min_element(values.begin(), values.end()));
  EXPECT_EQ(histogram.edges.back(), *std::max_element(values.begin(), values.end()));
}

}  // namespace
}  // namespace blocksim
