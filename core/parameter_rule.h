#pragma once
// What a block parameter's value must obey, as a predicate with the words that state it. A rule
// applies to a number, to every element of a vector, or to a text; the parameter table checks it
// and a broken rule is reported as "parameter 'w0' of Nleso must be positive, got -1".

#include <functional>
#include <string>
#include <vector>

namespace blocksim {

struct ParameterRule {
  std::function<bool(double)> number;            // for numbers and vector elements; or empty
  std::function<bool(const std::string&)> text;  // for text; or empty
  std::string statement;                         // "must be positive"

  bool Holds(double value) const { return !number || number(value); }
  bool Holds(const std::string& value) const { return !text || text(value); }
};

ParameterRule Finite();       // -inf < v < inf, the rule a number has unless it says otherwise
ParameterRule NotNan();       // any value but NaN; limits may be infinite
ParameterRule Positive();     // 0 < v < inf
ParameterRule NonNegative();  // 0 <= v < inf
ParameterRule NonZero();      // finite and not 0
ParameterRule AtLeast(double minimum);           // minimum <= v < inf
ParameterRule InRange(double low, double high);  // low <= v <= high
// A signal's width: 1 <= v <= kMaxPortWidth. The limit keeps a typo from asking for gigabytes
// (a million doubles is 8 MB per vector; a block holds several) before anything could say so.
inline constexpr int kMaxPortWidth = 1'000'000;
ParameterRule PortWidth();
// A count of ports a block declares from a parameter: 1 <= v <= kMaxPortCount.
inline constexpr int kMaxPortCount = 1024;
ParameterRule PortCount();
ParameterRule OneOf(std::vector<std::string> choices);
ParameterRule AnyText();

// Throws ParameterError for parameter `name` of block type `type`:
// "parameter '<name>' of <type> <rule>", where `rule` reads as a predicate ("must be positive,
// got 0"). Every check of a block parameter, by its table or by its constructor, ends here.
[[noreturn]] void FailParameter(const std::string& type, const std::string& name,
                                const std::string& rule);

}  // namespace blocksim
