#include "blocks/nonlinear/logical_operator.h"

namespace blocksim {
namespace {

const ParameterTable<LogicalOperatorSettings>& Table() {
  using S = LogicalOperatorSettings;
  static const ParameterTable<S> table(
      "LogicalOperator",
      {Field("op", &S::op, "", "the operation")
           .Rule(OneOf({"AND", "OR", "XOR", "NAND", "NOR", "NOT"})),
       Field("inputs", &S::inputs, "", "the number of inputs (1 for NOT, at least 2 otherwise)")
           .Rule(PortCount()),
       Field("width", &S::width, "", "the width of every input and of y").Rule(PortWidth())});
  return table;
}

}  // namespace

LogicalOperator::LogicalOperator(const LogicalOperatorSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  const bool unary = settings_.op == "NOT";
  if (unary ? settings_.inputs != 1 : settings_.inputs < 2) {
    FailParameter(type(), "inputs",
                  std::string(unary ? "must be 1 for NOT" : "must be at least 2 for ") +
                      (unary ? "" : settings_.op) + ", got " + std::to_string(settings_.inputs));
  }
  for (int k = 1; k <= settings_.inputs; ++k) {
    u_.push_back(DeclareInput("u" + std::to_string(k), settings_.width));
  }
  DeclareOutput("y", settings_.width, "", Feedthrough::All());
}

BlockType LogicalOperator::Describe() {
  return DescribeBlock<LogicalOperator>(
      Table(), BlockCategory::kNonlinear,
      "Boolean logic over its inputs (non-zero is true): AND, OR, XOR, NAND, NOR, NOT.",
      "y = 1 if op(u1 != 0, ..., um != 0) holds, else 0");
}

void LogicalOperator::CalcOutput(int, const Context& context, VectorRef output) const {
  const std::string& op = settings_.op;
  for (Eigen::Index i = 0; i < output.size(); ++i) {
    int trues = 0;
    for (int port : u_) trues += context.input(port)[i] != 0 ? 1 : 0;
    const int m = settings_.inputs;
    const bool y = op == "AND"    ? trues == m
                   : op == "OR"   ? trues > 0
                   : op == "XOR"  ? trues % 2 == 1
                   : op == "NAND" ? trues < m
                   : op == "NOR"  ? trues == 0
                                  : trues == 0;  // NOT
    output[i] = y ? 1.0 : 0.0;
  }
}

}  // namespace blocksim
