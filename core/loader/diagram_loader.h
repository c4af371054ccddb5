#pragma once
// Loading a diagram file (docs/diagram-format.md): the one entry point from text to a runnable
// experiment.
//
//   LoadedDiagram loaded = LoadDiagram("diagrams/paper/fig4.xml", StandardBlocks(), options);
//   CompiledModel model = CompileLoaded(loaded);
//   Simulator simulator(model, loaded.config, loaded.logs);
//
// Every error is a blocksim::Error whose origin is "file:line:column" of the element at fault
// (attributes have no position of their own, so they are reported at their element).

#include <string>

#include "core/block_registry.h"
#include "core/compiled_model.h"
#include "core/loader/loaded_diagram.h"

namespace blocksim {

// Reads the diagram at `path` and every model it uses, evaluates the parameters (after
// options.overrides), and builds the Diagram with blocks from `registry`.
LoadedDiagram LoadDiagram(const std::string& path, const BlockRegistry& registry,
                          const LoadOptions& options = {});

// Compiles the loaded diagram (moving its Diagram out) and checks every logged signal against
// the compiled model, so that an unknown port or an element past a signal's width is reported
// at its <signal>. Compile errors carry the origin of the block or connection at fault.
CompiledModel CompileLoaded(LoadedDiagram& loaded);

}  // namespace blocksim
