#pragma once
// The parameters of a diagram or model file, evaluated into the Scope its values are evaluated
// in. Parameters are evaluated in order, each over those before it; a file sees only its own
// parameters, and a model receives values from its user through the model block's attributes.

#include <string>
#include <utility>
#include <vector>

#include "core/loader/diagram_spec.h"
#include "core/loader/expression.h"
#include "core/loader/loaded_diagram.h"

namespace blocksim {

// An override (--set name=value) replaces the text of the diagram parameter it names before
// that parameter is evaluated, so it may use the parameters defined before it. Throws Error at
// the root element for an override that names no parameter. Fills `evaluated` in order.
Scope EvaluateDiagramParameters(const DiagramSpec& diagram,
                                const std::vector<std::pair<std::string, std::string>>& overrides,
                                std::vector<DiagramParameter>& evaluated);

// The parameters of the model instance `block` (full name `full_name`): each attribute of the
// block overrides the model parameter of the same name and is evaluated in `outer`, the scope of
// the file that names the model; the other parameters take their defaults, evaluated in the
// model's scope. Throws at the block for an attribute the model has no parameter for and for a
// parameter without a default that the block leaves unset.
Scope EvaluateModelParameters(const DiagramSpec& model, const BlockSpec& block,
                              const std::string& full_name, const Scope& outer);

}  // namespace blocksim
