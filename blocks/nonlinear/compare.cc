#include "blocks/nonlinear/compare.h"

#include <map>

namespace blocksim {
namespace {

const ParameterTable<CompareSettings>& Table() {
  using S = CompareSettings;
  static const ParameterTable<S> table(
      "Compare",
      {Field("relation", &S::relation, "",
             "how u compares with the constant where y is 1: a symbol (XML writes < "
             "as &lt;) or its word, which needs no escape")
           .Rule(OneOf({"==", "!=", "<", "<=", ">", ">=", "eq", "ne", "lt", "le", "gt", "ge"})),
       Field("constant", &S::constant, "", "the value u is compared with"),
       Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

// The symbol a relation's word stands for; a symbol stands for itself.
std::string Symbol(const std::string& relation) {
  static const std::map<std::string, std::string> symbols = {
      {"eq", "=="}, {"ne", "!="}, {"lt", "<"}, {"le", "<="}, {"gt", ">"}, {"ge", ">="}};
  const auto word = symbols.find(relation);
  return word == symbols.end() ? relation : word->second;
}

// Whether the relation holds for a held side of u - constant (-1, 0 or +1).
bool Holds(const std::string& relation, double side) {
  if (relation == "==") return side == 0;
  if (relation == "!=") return side != 0;
  if (relation == "<") return side < 0;
  if (relation == "<=") return side <= 0;
  if (relation == ">") return side > 0;
  return side >= 0;
}

}  // namespace

Compare::Compare(const CompareSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  settings_.relation = Symbol(settings_.relation);
  u_ = DeclareInput("u", settings_.width);
  DeclareOutput("y", settings_.width, "", Feedthrough::All());
  DeclareZeroCrossings(settings_.width);
}

BlockType Compare::Describe() {
  return DescribeBlock<Compare>(
      Table(), BlockCategory::kNonlinear,
      "1 where its input stands in a relation to a constant, 0 elsewhere.",
      "y = 1 if u <relation> constant, else 0");
}

void Compare::CalcOutput(int, const Context& context, VectorRef output) const {
  for (Eigen::Index i = 0; i < output.size(); ++i) {
    output[i] = Holds(settings_.relation, context.mode(static_cast<int>(i))) ? 1.0 : 0.0;
  }
}

void Compare::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions = context.input(u_).array() - settings_.constant;
}

}  // namespace blocksim
