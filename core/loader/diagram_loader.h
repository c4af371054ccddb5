#pragma once
// Loading a diagram file (docs/diagram-format.md): the one entry point from text to a runnable
// experiment.
//
//   LoadedFile file = LoadDiagram("diagrams/paper/fig4.xml", registry, options);
//   CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
//   Simulator simulator(model, file.loaded.config, file.loaded.logs);
//
// A study reads the files once (DiagramSource) and loads one instance per run from it.
//
// Every error is a blocksim::Error whose origin is "file:line:column" of the element at fault
// (attributes have no position of their own, so they are reported at their element).

#include <string>

#include "core/block_registry.h"
#include "core/compiled_model.h"
#include "core/loader/diagram_source.h"
#include "core/loader/loaded_diagram.h"

namespace blocksim {

// Evaluates the parameters of `source` (after options.overrides), reads its settings (after
// options.simulation) and builds its Diagram with blocks from `registry`. Reads no file.
LoadedFile LoadDiagram(const DiagramSource& source, const BlockRegistry& registry,
                       const LoadOptions& options = {});

// Reads the diagram at `path` and every model it uses, then loads it as above.
LoadedFile LoadDiagram(const std::string& path, const BlockRegistry& registry,
                       const LoadOptions& options = {});

// Compiles the diagram and checks every logged signal against the compiled model, so that an
// unknown port or an element past a signal's width is reported at its <signal>. Compile errors
// carry the origin of the block or connection at fault.
CompiledModel CompileLoaded(Diagram diagram, const LoadedDiagram& loaded);

}  // namespace blocksim
