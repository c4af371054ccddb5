#include "blocks/math/fcn.h"

#include <muParser.h>

#include <algorithm>
#include <sstream>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<FcnSettings>& Table() {
  using S = FcnSettings;
  static const ParameterTable<S> table(
      "Fcn",
      {Field("expression", &S::expression, "",
             "the outputs as expressions separated by commas, e.g. \"x_2, -x_1\"")
           .Required(),
       Field("inputs", &S::inputs, "", "the input names, separated by blanks (none for a source)")
           .Structural(),
       Field("widths", &S::widths, "", "the width of each input, in order; 1 each if not given")
           .Structural(),
       Field("constants", &S::constants, "", "names of constants the expression reads"),
       Field("values", &S::values, "", "the value of each constant, in order")});
  return table;
}

// The variables of one compiled expression: the parser reads them through the pointers it was
// given, so they live beside it.
struct FcnWorkspace final : Workspace {
  explicit FcnWorkspace(size_t size) : variables(size, 0.0) {}
  std::vector<double> variables;
  mu::Parser parser;
};

std::vector<std::string> SplitNames(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> names;
  for (std::string name; stream >> name;) names.push_back(name);
  return names;
}

// Binds the inputs' elements to `variables` (one per name) in `parser`.
void BindVariables(const std::vector<std::string>& names, std::vector<double>& variables,
                   mu::Parser& parser) {
  for (size_t i = 0; i < names.size(); ++i) parser.DefineVar(names[i], &variables[i]);
}

void BindConstants(const FcnSettings& settings, mu::Parser& parser) {
  const std::vector<std::string> constants = SplitNames(settings.constants);
  for (size_t i = 0; i < constants.size(); ++i) {
    parser.DefineConst(constants[i], settings.values[i]);
  }
}

// Turns the expression into bytecode once, here, not in a run; returns the number of results.
int Parse(const FcnSettings& settings, mu::Parser& parser) {
  parser.SetExpr(settings.expression);
  int results = 0;
  parser.Eval(results);
  return results;
}

}  // namespace

Fcn::Fcn(const FcnSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  const std::vector<std::string> input_names = SplitNames(settings_.inputs);
  const std::vector<std::string> constant_names = SplitNames(settings_.constants);
  std::vector<int> widths(input_names.size(), 1);
  if (!settings_.widths.empty()) {
    CheckSize(type(), "widths", settings_.widths.size(), input_names.size(), "one per input");
    widths = CheckWidths(type(), ToIntegers(type(), settings_.widths, "widths"), "widths");
  }
  CheckSize(type(), "values", settings_.values.size(), constant_names.size(), "one per constant");

  std::vector<std::string> taken = {"t"};
  const auto claim = [&](const std::string& name, const std::string& parameter) {
    if (std::find(taken.begin(), taken.end(), name) != taken.end()) {
      FailParameter(type(), parameter, "names '" + name + "' twice (t is the time)");
    }
    taken.push_back(name);
  };
  variable_names_ = {"t"};
  std::vector<std::vector<std::string>> element_names;  // per input
  for (size_t port = 0; port < input_names.size(); ++port) {
    claim(input_names[port], "inputs");
    std::vector<std::string> names = {input_names[port]};
    if (widths[port] > 1) {
      names.clear();
      for (int k = 1; k <= widths[port]; ++k) {
        names.push_back(input_names[port] + "_" + std::to_string(k));
        claim(names.back(), "inputs");
      }
    }
    variable_names_.insert(variable_names_.end(), names.begin(), names.end());
    element_names.push_back(std::move(names));
  }
  for (const std::string& name : constant_names) claim(name, "constants");

  std::vector<double> variables(variable_names_.size(), 0.0);
  mu::Parser parser;
  int outputs = 0;
  const auto bind = [&](const std::string& parameter, const auto& step) {
    try {
      step();
    } catch (const mu::Parser::exception_type& e) {
      FailParameter(type(), parameter, "cannot be used: " + e.GetMsg());
    }
  };
  bind("inputs", [&] { BindVariables(variable_names_, variables, parser); });
  bind("constants", [&] { BindConstants(settings_, parser); });
  bind("expression", [&] { outputs = Parse(settings_, parser); });
  const mu::varmap_type used = parser.GetUsedVar();
  std::vector<int> feedthrough;
  for (size_t port = 0; port < input_names.size(); ++port) {
    inputs_.push_back(DeclareInput(input_names[port], widths[port]));
    const auto& names = element_names[port];
    if (std::any_of(names.begin(), names.end(), [&](const auto& n) { return used.count(n); })) {
      feedthrough.push_back(inputs_.back());
    }
  }
  DeclareOutput("y", outputs, "", Feedthrough::Of(std::move(feedthrough)));
}

BlockType Fcn::Describe() {
  return DescribeBlock<Fcn>(
      Table(), BlockCategory::kMath,
      "Outputs computed by expressions of its inputs, the time and named constants (Van der "
      "Pol's right-hand side in one block).",
      "y = (f_1(u, t, p), ..., f_m(u, t, p)), the m comma-separated expressions; an input x of "
      "width n > 1 is read as x_1 .. x_n",
      {{"expression", std::string("2*u + sin(t)")}});
}

std::unique_ptr<Workspace> Fcn::MakeWorkspace() const {
  auto workspace = std::make_unique<FcnWorkspace>(variable_names_.size());
  BindVariables(variable_names_, workspace->variables, workspace->parser);
  BindConstants(settings_, workspace->parser);
  Parse(settings_, workspace->parser);
  return workspace;
}

void Fcn::CalcOutput(int, const Context& context, VectorRef output) const {
  auto& workspace = context.workspace<FcnWorkspace>();
  double* variable = workspace.variables.data();
  *variable++ = context.time();
  for (int port : inputs_) {
    const ConstVectorRef u = context.input(port);
    variable = std::copy(u.data(), u.data() + u.size(), variable);
  }
  int results = 0;
  const double* y = workspace.parser.Eval(results);
  std::copy(y, y + results, output.data());
}

}  // namespace blocksim
