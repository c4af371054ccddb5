#pragma once
// Shared by the primitive block tests: vector comparison and parameter-error checks.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/eigen_types.h"
#include "core/errors.h"

namespace blocksim::testing {

inline void ExpectVectorNear(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected,
                             double tolerance = 1e-12) {
  ASSERT_EQ(actual.size(), expected.size());
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual[i], expected[i], tolerance) << "element " << i;
  }
}

inline Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double value : values) v[i++] = value;
  return v;
}

// Runs `build`, which must throw ParameterError for `parameter` with `rule` in its message.
inline void ExpectParameterError(const std::function<void()>& build, const std::string& parameter,
                                 const std::string& rule) {
  try {
    build();
    ADD_FAILURE() << "no ParameterError for '" << parameter << "'";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), parameter);
    EXPECT_NE(e.message().find("'" + parameter + "'"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find(rule), std::string::npos) << e.message();
  }
}

}  // namespace blocksim::testing
