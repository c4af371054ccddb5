#include "apps/prepared_diagram.h"

#include "apps/figure_builder.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"

namespace blocksim {
namespace {

LoadedDiagram LoadWithSettings(const std::string& path, const LoadOptions& options,
                               const SettingsOverrides& settings) {
  LoadedDiagram loaded = LoadDiagram(path, StandardBlocks(), options);
  if (settings.solver) loaded.config.solver = *settings.solver;
  if (settings.stop) loaded.config.stop = *settings.stop;
  if (settings.step) loaded.config.step = *settings.step;
  return loaded;
}

}  // namespace

PreparedDiagram::PreparedDiagram(const std::string& path, const LoadOptions& options,
                                 const SettingsOverrides& settings)
    : loaded_(LoadWithSettings(path, options, settings)),
      model_(CompileLoaded(loaded_)),
      simulator_(model_, loaded_.config, loaded_.logs) {
  CheckFigureSignals(loaded_.figures, simulator_.log().names());
}

}  // namespace blocksim
