#include "apps/envelope.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/errors.h"

namespace blocksim {
namespace {

SignalLog Log(const std::vector<std::string>& names, const std::vector<std::vector<double>>& rows) {
  SignalLog log(names);
  double time = 0;
  for (const std::vector<double>& row : rows) {
    log.Append(time, row.data());
    time += 0.5;
  }
  return log;
}

TEST(EnvelopeTest, ThreeRunsByHand) {
  // y over the runs at t = 0, 0.5, 1:  (1, 2, 3), (2, 2, 2), (3, 5, 4).
  const SignalLog a = Log({"y"}, {{1}, {2}, {3}});
  const SignalLog b = Log({"y"}, {{2}, {2}, {5}});
  const SignalLog c = Log({"u", "y"}, {{9, 3}, {9, 2}, {9, 4}});  // y found by name
  const Envelope envelope = SignalEnvelope({&a, &b, &c}, "y");
  EXPECT_EQ(envelope.runs, 3);
  EXPECT_EQ(envelope.time, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(envelope.min, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(envelope.max, (std::vector<double>{3, 2, 5}));
  EXPECT_EQ(envelope.mean, (std::vector<double>{2, 2, 4}));
  // Sample std: sqrt(((1 - 2)^2 + 0 + (3 - 2)^2) / 2) = 1, then 0, then 1.
  EXPECT_EQ(envelope.std, (std::vector<double>{1, 0, 1}));
}

TEST(EnvelopeTest, AShorterRunCutsTheRowsAndRunsWithoutTheSignalDoNotCount) {
  const SignalLog a = Log({"y"}, {{1}, {2}, {3}});
  const SignalLog b = Log({"y"}, {{3}, {4}});
  const SignalLog other = Log({"u"}, {{7}, {7}, {7}});
  const Envelope envelope = SignalEnvelope({&a, &other, &b}, "y");
  EXPECT_EQ(envelope.runs, 2);
  EXPECT_EQ(envelope.time, (std::vector<double>{0, 0.5}));
  EXPECT_EQ(envelope.mean, (std::vector<double>{2, 3}));
  EXPECT_DOUBLE_EQ(envelope.std[0], std::sqrt(2.0));
}

TEST(EnvelopeTest, OneRunHasNoStandardDeviation) {
  const SignalLog a = Log({"y"}, {{1}, {2}});
  const Envelope envelope = SignalEnvelope({&a}, "y");
  EXPECT_EQ(envelope.min, envelope.max);
  EXPECT_TRUE(std::isnan(envelope.std[0]));
}

TEST(EnvelopeTest, NoRunWithTheSignalIsAnError) {
  const SignalLog a = Log({"u"}, {{1}});
  EXPECT_THROW(SignalEnvelope({&a}, "y"), Error);
  EXPECT_THROW(SignalEnvelope({}, "y"), Error);
}

}  // namespace
}  // namespace blocksim
