#pragma once
// The checks and conversions that a block's constructor makes across its parameters, where one
// parameter's rule depends on another (a vector's size on an order). Rules of one parameter
// alone are in its ParameterTable field. Both report through FailParameter
// (core/parameter_rule.h), so every block words a bad parameter the same way.

#include <cstddef>
#include <string>
#include <vector>

#include "core/eigen_types.h"
#include "core/parameter_rule.h"

namespace blocksim {

// A vector parameter with exactly `expected` elements; `why` says where the count comes from.
void CheckSize(const std::string& type, const std::string& name, std::size_t actual,
               std::size_t expected, const std::string& why);

// One width per port: at least one port, each of width at least 1.
std::vector<int> CheckWidths(const std::string& type, std::vector<int> widths,
                             const std::string& name);

// Whole numbers, as a vector parameter holds them (e.g. Mux's widths "[2 1]").
std::vector<int> ToIntegers(const std::string& type, const std::vector<double>& values,
                            const std::string& name);

// A vector parameter as an Eigen vector.
Eigen::VectorXd ToEigen(const std::vector<double>& values);

// `values` unchanged if it has at least one element.
Eigen::VectorXd CheckNonEmpty(const std::string& type, Eigen::VectorXd values,
                              const std::string& name);

// An initial value for `size` elements: one value, used for every element, or exactly `size`.
Eigen::VectorXd BroadcastInitial(const std::string& type, const Eigen::VectorXd& values, int size,
                                 const std::string& name);

// One factor per character of `text`: +1 for `positive`, -1 for `negative` (Sum's "+-",
// Product's "*/"). At least one character; any other character is an error.
std::vector<double> ParseOperators(const std::string& type, const std::string& text, char positive,
                                   char negative, const std::string& name);

}  // namespace blocksim
