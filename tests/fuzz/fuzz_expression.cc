// libFuzzer target: the input is a parameter expression, or a list of them, as a diagram's
// attribute would hold it, evaluated over a few defined names; it is also checked as a
// parameter name. A blocksim::Error is the expected answer to a bad expression; anything else
// is a finding, and so is a "successful" evaluation that is not finite, unless it is an
// infinity the text asks for by name (lower="-inf").

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "core/loader/expression.h"

namespace {

blocksim::Scope MakeScope() {
  blocksim::Scope scope;
  scope.Define("omega0", 35);
  scope.Define("b0", 1.755116751748913);
  scope.Define("T_ext", -2);
  scope.Define("tiny", 1e-300);
  return scope;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const blocksim::Scope scope = MakeScope();
  const std::string text(reinterpret_cast<const char*>(data), size);
  blocksim::CheckParameterName(text);
  try {
    for (double value : blocksim::EvaluateVector(text, scope, {"fuzz"}, "expression")) {
      const bool asked_for = std::isinf(value) && text.find("inf") != std::string::npos;
      if (!std::isfinite(value) && !asked_for) std::abort();
    }
  } catch (const blocksim::Error&) {
    // Rejected with a message: what a bad expression should get.
  }
  return 0;
}
