// CompileLoaded lives apart from LoadDiagram so that loading alone does not pull in the engine.
#include "core/loader/diagram_loader.h"

namespace blocksim {

CompiledModel CompileLoaded(LoadedDiagram& loaded) {
  CompiledModel model = CompiledModel::Compile(std::move(loaded.diagram));
  for (size_t i = 0; i < loaded.logs.size(); ++i) {
    const LogRequest& log = loaded.logs[i];
    const Origin& origin = loaded.log_origins[i];
    SignalSlot slot;
    try {
      slot = model.FindSignal(log.port);
    } catch (const CompileError& e) {
      throw CompileError(origin, "<signal port=\"" + log.port + "\">: " + e.message());
    }
    if (log.element >= slot.width) {
      throw CompileError(origin, "<signal port=\"" + log.port + "\">: element " +
                                     std::to_string(log.element) + " is past the signal's width " +
                                     std::to_string(slot.width) + " (elements count from 0)");
    }
  }
  return model;
}

}  // namespace blocksim
