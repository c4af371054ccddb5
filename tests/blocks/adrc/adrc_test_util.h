#pragma once
// Helpers shared by the ADRC block tests.

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "core/eigen_types.h"
#include "core/errors.h"

namespace blocksim::testing {

inline Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double value : values) v[i++] = value;
  return v;
}

// Element-wise |actual - expected| <= tolerance, with the index of the first miss.
inline ::testing::AssertionResult VectorNear(const Eigen::VectorXd& actual,
                                             const Eigen::VectorXd& expected, double tolerance) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure()
           << "size " << actual.size() << " != expected size " << expected.size();
  }
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    if (!(std::abs(actual[i] - expected[i]) <= tolerance)) {
      return ::testing::AssertionFailure()
             << "element " << i << ": " << actual[i] << " != expected " << expected[i]
             << " (tolerance " << tolerance << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// `make` throws a ParameterError that names `parameter` both as its parameter and in its text.
template <class Make>
void ExpectParameterError(Make&& make, const std::string& parameter) {
  try {
    make();
    ADD_FAILURE() << "expected a ParameterError for '" << parameter << "'";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), parameter) << e.what();
    EXPECT_NE(std::string(e.what()).find("'" + parameter + "'"), std::string::npos) << e.what();
  }
}

}  // namespace blocksim::testing
