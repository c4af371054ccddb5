#include "core/loader/parameter_scope.h"

#include <algorithm>
#include <optional>

#include "core/base/join_names.h"

namespace blocksim {
namespace {

std::string ParameterNames(const DiagramSpec& spec) {
  return JoinNames(spec.parameters, &ParameterDefinition::name);
}

bool HasParameter(const DiagramSpec& spec, const std::string& name) {
  return std::any_of(spec.parameters.begin(), spec.parameters.end(),
                     [&](const ParameterDefinition& p) { return p.name == name; });
}

}  // namespace

Scope EvaluateDiagramParameters(const DiagramSpec& diagram,
                                const std::vector<std::pair<std::string, std::string>>& overrides,
                                std::vector<DiagramParameter>& evaluated) {
  for (const auto& [name, text] : overrides) {
    if (!HasParameter(diagram, name)) {
      throw Error(diagram.origin, "--set " + name + "=" + text + ": diagram '" + diagram.name +
                                      "' has no parameter '" + name +
                                      "' (its parameters: " + ParameterNames(diagram) + ")");
    }
  }
  Scope scope;
  for (const ParameterDefinition& parameter : diagram.parameters) {
    std::string text = *parameter.value;  // the spec parser requires a value in diagrams
    std::string what = "parameter '" + parameter.name + "'";
    // The last override of a name wins, as on a command line.
    for (const auto& [name, override_text] : overrides) {
      if (name == parameter.name) {
        text = override_text;
        what = "--set " + name + "=" + override_text;
      }
    }
    const double value = EvaluateNumber(text, scope, parameter.origin, what);
    scope.Define(parameter.name, value);
    evaluated.push_back({parameter.name, value, text, parameter.unit, parameter.origin});
  }
  return scope;
}

Scope EvaluateModelParameters(const DiagramSpec& model, const BlockSpec& block,
                              const std::string& full_name, const Scope& outer) {
  const std::string instance = "block '" + full_name + "'";
  std::vector<std::pair<std::string, double>> given;
  for (const Argument& argument : block.arguments) {
    if (!HasParameter(model, argument.name)) {
      throw Error(block.origin, instance + ": model '" + model.name + "' (" + model.path +
                                    ") has no parameter '" + argument.name +
                                    "' (its parameters: " + ParameterNames(model) + ")");
    }
    given.emplace_back(argument.name,
                       EvaluateNumber(argument.text, outer, block.origin,
                                      instance + ": parameter '" + argument.name + "'"));
  }
  Scope scope;
  for (const ParameterDefinition& parameter : model.parameters) {
    const auto override_value = std::find_if(given.begin(), given.end(), [&](const auto& entry) {
      return entry.first == parameter.name;
    });
    if (override_value != given.end()) {
      scope.Define(parameter.name, override_value->second);
    } else if (parameter.value) {
      scope.Define(parameter.name, EvaluateNumber(*parameter.value, scope, parameter.origin,
                                                  "parameter '" + parameter.name + "' of model '" +
                                                      model.name + "' (in " + instance + ")"));
    } else {
      throw Error(block.origin, instance + ": model '" + model.name + "' needs parameter '" +
                                    parameter.name + "' (declared at " + parameter.origin.where +
                                    ")");
    }
  }
  return scope;
}

}  // namespace blocksim
