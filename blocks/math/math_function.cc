#include "blocks/math/math_function.h"

#include <cmath>
#include <vector>

namespace blocksim {
namespace {

using Function = MathFunction::Function;

struct Named {
  const char* name;
  Function function;
};
const std::vector<Named>& Functions() {
  static const std::vector<Named> functions = {
      {"abs", Function::kAbs},   {"sqrt", Function::kSqrt}, {"exp", Function::kExp},
      {"log", Function::kLog},   {"sin", Function::kSin},   {"cos", Function::kCos},
      {"tanh", Function::kTanh}, {"sign", Function::kSign}, {"pow", Function::kPow},
      {"min", Function::kMin},   {"max", Function::kMax}};
  return functions;
}

std::vector<std::string> FunctionNames() {
  std::vector<std::string> names;
  for (const Named& named : Functions()) names.emplace_back(named.name);
  return names;
}

const ParameterTable<MathSettings>& Table() {
  using S = MathSettings;
  static const ParameterTable<S> table(
      "Math", {Field("function", &S::function, "",
                     "abs, sqrt, exp, log, sin, cos, tanh or sign of u; pow (u^v), min or max "
                     "of u and v")
                   .Rule(OneOf(FunctionNames())),
               Field("width", &S::width, "", "the width of u, v and y").Rule(PortWidth())});
  return table;
}

bool Binary(Function f) {
  return f == Function::kPow || f == Function::kMin || f == Function::kMax;
}
bool Switches(Function f) {
  return f == Function::kAbs || f == Function::kSign || f == Function::kMin || f == Function::kMax;
}

}  // namespace

MathFunction::MathFunction(const MathSettings& settings) : Block(Table().block_type()) {
  Table().Check(settings);
  for (const Named& named : Functions()) {
    if (settings.function == named.name) function_ = named.function;
  }
  u_ = DeclareInput("u", settings.width);
  if (Binary(function_)) v_ = DeclareInput("v", settings.width);
  DeclareOutput("y", settings.width, "", Feedthrough::All());
  if (Switches(function_)) DeclareZeroCrossings(settings.width);
}

BlockType MathFunction::Describe() {
  return DescribeBlock<MathFunction>(
      Table(), BlockCategory::kMath, "One elementary function of its input(s), element by element.",
      "y = f(u) for abs, sqrt, exp, log, sin, cos, tanh, sign; y = f(u, v) for pow (u^v), min, "
      "max");
}

void MathFunction::CalcOutput(int, const Context& context, VectorRef output) const {
  const ConstVectorRef u = context.input(u_);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const double x = u[i];
    const double mode = Switches(function_) ? context.mode(static_cast<int>(i)) : 0.0;
    const double w = v_ >= 0 ? context.input(v_)[i] : 0.0;
    switch (function_) {
      case Function::kAbs:
        output[i] = mode < 0 ? -x : x;
        break;
      case Function::kSqrt:
        output[i] = std::sqrt(x);
        break;
      case Function::kExp:
        output[i] = std::exp(x);
        break;
      case Function::kLog:
        output[i] = std::log(x);
        break;
      case Function::kSin:
        output[i] = std::sin(x);
        break;
      case Function::kCos:
        output[i] = std::cos(x);
        break;
      case Function::kTanh:
        output[i] = std::tanh(x);
        break;
      case Function::kSign:
        output[i] = mode;
        break;
      case Function::kPow:
        output[i] = std::pow(x, w);
        break;
      case Function::kMin:
        output[i] = mode < 0 ? x : w;
        break;
      case Function::kMax:
        output[i] = mode > 0 ? x : w;
        break;
    }
  }
}

void MathFunction::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  if (!Switches(function_)) return;  // a smooth function declared no crossings
  if (v_ >= 0) {
    functions = context.input(u_) - context.input(v_);
  } else {
    functions = context.input(u_);
  }
}

}  // namespace blocksim
