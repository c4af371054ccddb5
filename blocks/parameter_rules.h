#pragma once
// Range rules for block parameters, bound to one block type (used by the plants, the ADRC
// blocks and the indices); the shape checks of ports, sample times and lists, and the failure
// message they share, are in parameter_checks.h.
// A broken rule throws ParameterError naming the block type, the parameter, the rule and the
// value, so that every block reports bad input the same way.

#include <cstddef>
#include <string>

namespace blocksim {

class ParameterRules {
 public:
  // A literal type name, so that each block's rules can be a constexpr constant.
  explicit constexpr ParameterRules(const char* block_type) : block_type_(block_type) {}

  const char* block_type() const { return block_type_; }

  // Each returns `value` when it obeys the rule.
  double Positive(const std::string& name, double value) const;     // 0 < value < inf
  double NonNegative(const std::string& name, double value) const;  // 0 <= value < inf
  double Finite(const std::string& name, double value) const;
  double NonZero(const std::string& name, double value) const;  // finite and not 0
  double InRange(const std::string& name, double value, double low, double high) const;
  int AtLeast(const std::string& name, int value, int minimum) const;
  // A vector parameter with exactly `expected` elements; `why` says where the count comes from.
  void Size(const std::string& name, std::size_t actual, std::size_t expected,
            const std::string& why) const;

  // "parameter '<name>' of <type> <rule>": `rule` reads as a predicate ("must be positive, got 0").
  [[noreturn]] void Fail(const std::string& name, const std::string& rule) const;

 private:
  const char* block_type_;
};

}  // namespace blocksim
