#pragma once
// Parameter expressions ("3*omega0", "Kt/(L*J*N)") evaluated with muParser over the named
// parameters of one diagram or model file, and lists of them for vector parameters.
//
// A list is split on its top-level commas if it has any ("a - b, c"); otherwise on top-level
// blanks that separate two complete operands, as inside MATLAB's brackets: "0.5 0.125" and
// "1 -2" are two elements, "a - b", "2 * a" and "-a" are one. Parentheses group: blanks and
// commas inside them never split ("min(a, b) 2" is two elements).

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/errors.h"

namespace blocksim {

// The names an expression may use, with their values, in definition order.
class Scope {
 public:
  void Define(const std::string& name, double value);
  const std::vector<std::pair<std::string, double>>& values() const { return values_; }
  // "omega0, T_ext", or "none", for messages.
  std::string Names() const;

 private:
  std::vector<std::pair<std::string, double>> values_;
};

// Why `name` cannot name a parameter (not an identifier, or one of the expression library's
// functions or constants such as "sin" or "_pi"), or nothing when it can.
std::optional<std::string> CheckParameterName(const std::string& name);

// The elements of a list, each trimmed; one element for a text without separators.
std::vector<std::string> SplitList(std::string_view text);

// Evaluates one expression. Throws Error at `origin` with a message that starts with `what`
// ("parameter 'k' of block 'g'"): for an empty text, a list of several values, an undefined
// name, a syntax error (with muParser's message and position) and a non-finite result.
double EvaluateNumber(const std::string& text, const Scope& scope, const Origin& origin,
                      const std::string& what);

// Evaluates a list of expressions; an element's error names its place in the list.
std::vector<double> EvaluateVector(const std::string& text, const Scope& scope,
                                   const Origin& origin, const std::string& what);

}  // namespace blocksim
