#pragma once
// Block parameters: their declared specification (name, kind, default, unit, help) and the values
// a block is constructed from. Values arrive already evaluated (expressions are the loader's
// business), so a block only reads numbers, vectors and text.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/base/errors.h"

namespace blocksim {

enum class ParameterKind { kNumber, kInteger, kVector, kText, kSeed };

const char* ToString(ParameterKind kind);

// A seed is a 64-bit word, kept apart from numbers so that it is exact over its whole range.
using ParameterValue = std::variant<double, std::vector<double>, std::string, std::uint64_t>;

// One documented parameter of a block type. A parameter without a default is required.
struct ParameterSpec {
  std::string name;
  ParameterKind kind = ParameterKind::kNumber;
  std::optional<ParameterValue> default_value;
  std::string unit;
  std::string help;
  std::string rule;      // what the value must obey ("must be positive"), for the docs
  bool tunable = false;  // a run may change it without a new compile (widths and orders may not)
  // A text that names a file: the loader takes a relative one from the folder of the diagram or
  // model file that names it, as it takes a model's src.
  bool path = false;
};

// Named parameter values. Accessors throw ParameterError naming the parameter when it is
// missing or of the wrong kind; a number is accepted where a vector is asked for (width 1).
class Parameters {
 public:
  Parameters() = default;
  Parameters(std::initializer_list<std::pair<const std::string, ParameterValue>> values);

  void Set(const std::string& name, ParameterValue value);
  bool Has(const std::string& name) const;
  const std::vector<std::pair<std::string, ParameterValue>>& entries() const { return values_; }

  double GetNumber(const std::string& name) const;
  int GetInteger(const std::string& name) const;
  std::vector<double> GetVector(const std::string& name) const;
  const std::string& GetText(const std::string& name) const;
  // A seed, or a number that is a whole, non-negative and exactly representable one.
  std::uint64_t GetSeed(const std::string& name) const;

 private:
  const ParameterValue& Get(const std::string& name) const;

  // Insertion order is kept so listings and error messages follow the author's order.
  std::vector<std::pair<std::string, ParameterValue>> values_;
};

// Formats a value for listings and messages: "0.5", "[3 105 1225]", "\"+-\"", "42".
std::string ToString(const ParameterValue& value);

}  // namespace blocksim
