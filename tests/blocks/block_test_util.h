#pragma once
// Helpers shared by the block tests: vectors from literals, element-wise comparison,
// parameter-error checks and registered examples with one parameter changed.

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "blocks/standard_blocks.h"
#include "core/base/errors.h"
#include "core/eigen_types.h"
#include "core/parameters.h"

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
    // Equal values pass even when infinite, where the difference is NaN.
    if (!(actual[i] == expected[i] || std::abs(actual[i] - expected[i]) <= tolerance)) {
      return ::testing::AssertionFailure()
             << "element " << i << ": " << actual[i] << " != expected " << expected[i]
             << " (tolerance " << tolerance << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

inline void ExpectVectorNear(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected,
                             double tolerance = 1e-12) {
  EXPECT_TRUE(VectorNear(actual, expected, tolerance));
}

// `make` throws a ParameterError that names `parameter` both as its parameter and in its
// message, and whose message contains `rule`.
template <class Make>
void ExpectParameterError(Make&& make, const std::string& parameter, const std::string& rule = "") {
  try {
    make();
    ADD_FAILURE() << "expected a ParameterError for '" << parameter << "'";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), parameter) << e.message();
    EXPECT_NE(e.message().find("'" + parameter + "'"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find(rule), std::string::npos) << e.message();
  }
}

// The example parameters `type` is registered with, with `name` set to `value`: a working set
// with one change, for tests of the registry path.
inline Parameters ExampleWith(const std::string& type, const std::string& name,
                              ParameterValue value) {
  Parameters parameters = StandardBlocks().Find(type)->example;
  parameters.Set(name, std::move(value));
  return parameters;
}

}  // namespace blocksim::testing
