#include "apps/prepared_diagram.h"

#include "apps/figure_builder.h"
#include "core/base/errors.h"
#include "core/loader/diagram_loader.h"

namespace blocksim {

PreparedDiagram::PreparedDiagram(const std::string& path, const BlockRegistry& registry,
                                 const LoadOptions& options)
    : PreparedDiagram(LoadDiagram(path, registry, options)) {}

PreparedDiagram::PreparedDiagram(LoadedFile file)
    : loaded_(std::move(file.loaded)),
      model_(CompileLoaded(std::move(file.diagram), loaded_)),
      simulator_(model_, loaded_.config, loaded_.logs),
      columns_(LoggedColumns(loaded_, model_, simulator_.log())) {
  CheckDistinctColumns(columns_, loaded_);
  CheckFigureSignals(loaded_.figures, simulator_.log().names());
}

void CheckUniqueName(const LoadedDiagram& loaded, std::set<std::string>& names) {
  if (!names.insert(loaded.name).second) {
    throw Error({loaded.path}, "another diagram of this command is also named '" + loaded.name +
                                   "'; their outputs would overwrite each other");
  }
}

}  // namespace blocksim
