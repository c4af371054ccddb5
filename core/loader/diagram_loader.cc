#include "core/loader/diagram_loader.h"

#include "core/loader/diagram_builder.h"
#include "core/loader/parameter_scope.h"
#include "core/loader/simulation_settings.h"
#include "core/loader/spec_parser.h"
#include "core/loader/xml_source.h"

namespace blocksim {

LoadedDiagram LoadDiagram(const std::string& path, const BlockRegistry& registry,
                          const LoadOptions& options) {
  const DiagramSpec spec = ParseSpec(XmlSource::Read(path));
  if (spec.kind != FileKind::kDiagram) {
    throw Error(spec.origin, "'" + path +
                                 "' is a <model>: run a <diagram> that uses it through "
                                 "a type=\"model\" block");
  }
  LoadedDiagram loaded{.name = spec.name,
                       .path = path,
                       .diagram = Diagram(spec.name),
                       .config = {},
                       .logs = {},
                       .log_origins = {},
                       .figures = spec.figures,
                       .parameters = {},
                       .blocks = {}};
  const Scope scope = EvaluateDiagramParameters(spec, options.overrides, loaded.parameters);
  if (spec.simulation) {
    loaded.config = ReadSimulation(*spec.simulation, scope);
    if (spec.simulation->seed) loaded.seed = *spec.simulation->seed;
  }
  if (options.seed) loaded.seed = *options.seed;
  DiagramBuilder builder(registry, loaded.seed);
  loaded.diagram = builder.Build(spec, scope);
  loaded.blocks = std::move(builder.instances());
  for (const LogSpec& log : spec.logs) {
    loaded.logs.push_back(log.request);
    loaded.log_origins.push_back(log.origin);
  }
  return loaded;
}

}  // namespace blocksim
