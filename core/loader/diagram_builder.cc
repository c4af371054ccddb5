#include "core/loader/diagram_builder.h"

#include <algorithm>
#include <filesystem>

#include "core/base/join_names.h"
#include "core/loader/block_builder.h"
#include "core/loader/parameter_scope.h"

namespace blocksim {

DiagramBuilder::DiagramBuilder(const DiagramSource& source, const BlockRegistry& registry,
                               std::uint64_t run_seed, std::vector<InstanceOverride> overrides)
    : source_(source), registry_(registry), run_seed_(run_seed), overrides_(std::move(overrides)) {}

Diagram DiagramBuilder::Build(const Scope& scope) {
  chain_ = {&source_.diagram()};
  std::map<std::string, std::string> diagram_names;
  for (const ParameterDefinition& parameter : source_.diagram().parameters) {
    diagram_names[parameter.name] = parameter.name;
  }
  set_names_ = {std::move(diagram_names)};
  Diagram diagram = BuildFile(source_.diagram(), scope, "");
  CheckEveryOverrideApplied(source_.diagram());
  return diagram;
}

BlockSpec DiagramBuilder::Overridden(const BlockSpec& block, const std::string& full_name) {
  BlockSpec result = block;
  for (InstanceOverride& override : overrides_) {
    if (override.instance != full_name) continue;
    override.applied = true;
    const auto written =
        std::find_if(result.arguments.begin(), result.arguments.end(),
                     [&](const Argument& a) { return a.name == override.attribute; });
    if (written != result.arguments.end()) {
      written->text = override.text;
    } else {
      result.arguments.push_back({override.attribute, override.text});
    }
  }
  return result;
}

std::string DiagramBuilder::SetName(const std::string& full_name, const std::string& argument,
                                    const std::string& text) const {
  const std::map<std::string, std::string>& names = set_names_.back();
  const auto found = names.find(text);
  return found != names.end() ? found->second : full_name + "." + argument;
}

void DiagramBuilder::RecordSetSeeds(const BlockSpec& block, const std::string& full_name) {
  const BlockType& type = registry_.Type(block.type);
  for (const Argument& argument : block.arguments) {
    if (type.Parameter(argument.name).kind != ParameterKind::kSeed) continue;
    set_seeds_.push_back(
        {full_name + "." + argument.name, SetName(full_name, argument.name, argument.text)});
  }
}

void DiagramBuilder::CheckEveryOverrideApplied(const DiagramSpec& diagram) const {
  for (const InstanceOverride& override : overrides_) {
    if (override.applied) continue;
    std::vector<std::string> names;
    for (const BlockInstance& instance : instances_) names.push_back(instance.full_name);
    throw Error(diagram.origin,
                "--set " + override.instance + "." + override.attribute + "=" + override.text +
                    ": diagram '" + diagram.name + "' has no block '" + override.instance +
                    "' (its blocks: " + JoinNames(names) + ", and the model instances above them)");
  }
}

Diagram DiagramBuilder::BuildFile(const DiagramSpec& spec, const Scope& scope,
                                  const std::string& prefix) {
  Diagram diagram(spec.name);
  for (const PortSpec& port : spec.inports) diagram.AddInport(port.name, port.origin);
  for (const PortSpec& port : spec.outports) diagram.AddOutport(port.name, port.origin);
  for (const BlockSpec& written : spec.blocks) {
    const std::string full_name = prefix + written.name;
    const BlockSpec block = Overridden(written, full_name);
    if (block.is_model()) {
      AddModelBlock(diagram, source_.Model(written), block, scope, full_name);
    } else {
      BuiltBlock built = BuildBlock(block, full_name, scope, registry_, run_seed_,
                                    std::filesystem::path(spec.path).parent_path().string());
      RecordSetSeeds(block, full_name);
      diagram.Add(block.name, std::move(built.block), std::move(built.recipe), block.origin);
      instances_.push_back(std::move(built.instance));
    }
  }
  for (const ConnectionSpec& connection : spec.connections) {
    diagram.Connect(connection.from, connection.to, connection.origin);
  }
  return diagram;
}

void DiagramBuilder::AddModelBlock(Diagram& diagram, const DiagramSpec& model,
                                   const BlockSpec& block, const Scope& scope,
                                   const std::string& full_name) {
  const std::string instance = "block '" + full_name + "'";
  const auto cycle = std::find(chain_.begin(), chain_.end(), &model);
  if (cycle != chain_.end()) {
    std::string chain;
    for (auto it = cycle; it != chain_.end(); ++it) chain += (*it)->path + " -> ";
    throw Error(block.origin,
                instance + ": model '" + model.path + "' includes itself: " + chain + model.path);
  }
  if (static_cast<int>(chain_.size()) > kMaxModelNesting) {
    throw Error(block.origin, instance + ": models nest more than " +
                                  std::to_string(kMaxModelNesting) + " levels deep");
  }
  const Scope model_scope = EvaluateModelParameters(model, block, full_name, scope);
  std::map<std::string, std::string> model_names;
  for (const ParameterDefinition& parameter : model.parameters) {
    const auto given = std::find_if(block.arguments.begin(), block.arguments.end(),
                                    [&](const Argument& a) { return a.name == parameter.name; });
    model_names[parameter.name] = given != block.arguments.end()
                                      ? SetName(full_name, parameter.name, given->text)
                                      : full_name + "." + parameter.name;
  }
  set_names_.push_back(std::move(model_names));
  chain_.push_back(&model);
  Diagram subsystem = BuildFile(model, model_scope, full_name + "/");
  chain_.pop_back();
  set_names_.pop_back();
  diagram.AddSubsystem(block.name, std::move(subsystem), block.origin);
}

}  // namespace blocksim
