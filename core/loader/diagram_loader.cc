#include "core/loader/diagram_loader.h"

#include "core/loader/diagram_builder.h"
#include "core/loader/parameter_scope.h"
#include "core/loader/simulation_settings.h"

namespace blocksim {
namespace {

// Splits the overrides: names with a '.' address an instance ("nleso/eso.w0"), the others the
// diagram's parameters.
void SplitOverrides(const std::vector<std::pair<std::string, std::string>>& all,
                    std::vector<std::pair<std::string, std::string>>& parameters,
                    std::vector<InstanceOverride>& instances) {
  for (const auto& [name, text] : all) {
    const auto dot = name.rfind('.');
    if (dot == std::string::npos) {
      parameters.emplace_back(name, text);
    } else {
      instances.push_back({name.substr(0, dot), name.substr(dot + 1), text});
    }
  }
}

void ApplySimulationOverrides(const SimulationOverrides& overrides, SimulatorConfig& config) {
  if (overrides.solver) config.solver = *overrides.solver;
  if (overrides.stop) config.stop = *overrides.stop;
  if (overrides.step) config.step = *overrides.step;
  if (overrides.rtol) config.rtol = *overrides.rtol;
  if (overrides.atol) config.atol = *overrides.atol;
}

}  // namespace

LoadedFile LoadDiagram(const DiagramSource& source, const BlockRegistry& registry,
                       const LoadOptions& options) {
  const DiagramSpec& spec = source.diagram();
  LoadedDiagram loaded;
  loaded.name = spec.name;
  loaded.path = spec.path;
  loaded.content_hash = spec.content_hash;
  loaded.figures = spec.figures;
  std::vector<std::pair<std::string, std::string>> parameter_overrides;
  std::vector<InstanceOverride> instance_overrides;
  SplitOverrides(options.overrides, parameter_overrides, instance_overrides);
  const Scope scope = EvaluateDiagramParameters(spec, parameter_overrides, loaded.parameters);
  if (spec.simulation) {
    loaded.config = ReadSimulation(*spec.simulation, scope);
    if (spec.simulation->seed) loaded.seed = *spec.simulation->seed;
  }
  ApplySimulationOverrides(options.simulation, loaded.config);
  CheckRunLimits(loaded.config, options.limits,
                 spec.simulation ? spec.simulation->origin : spec.origin);
  if (options.seed) loaded.seed = *options.seed;
  DiagramBuilder builder(source, registry, loaded.seed, std::move(instance_overrides));
  Diagram diagram = builder.Build(scope);
  loaded.blocks = std::move(builder.instances());
  loaded.set_seeds = std::move(builder.set_seeds());
  for (const LogSpec& log : spec.logs) {
    loaded.logs.push_back(log.request);
    loaded.log_origins.push_back(log.origin);
  }
  return {std::move(diagram), std::move(loaded)};
}

LoadedFile LoadDiagram(const std::string& path, const BlockRegistry& registry,
                       const LoadOptions& options) {
  return LoadDiagram(DiagramSource::Read(path), registry, options);
}

}  // namespace blocksim
