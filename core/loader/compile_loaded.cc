// CompileLoaded lives apart from LoadDiagram so that loading alone does not pull in the engine.
#include "core/loader/diagram_loader.h"

namespace blocksim {

CompiledModel CompileLoaded(Diagram diagram, const LoadedDiagram& loaded) {
  CompiledModel model = CompiledModel::Compile(std::move(diagram));
  for (size_t i = 0; i < loaded.logs.size(); ++i) {
    const LogRequest& log = loaded.logs[i];
    try {
      model.FindSignal(log.port, log.element);
    } catch (const CompileError& e) {
      throw CompileError(loaded.log_origins[i],
                         "<signal port=\"" + log.port + "\">: " + e.message());
    }
  }
  return model;
}

}  // namespace blocksim
