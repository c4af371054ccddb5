#pragma once
// The execution order of a flattened diagram's output ports: a topological order over
// direct-feedthrough edges (output o of block B comes after the output driving input i of B only
// if o declares feedthrough from i). A cycle is an algebraic loop, reported as a CompileError
// that prints it port by port: "a.y -> b.u -> b.y -> a.u -> a.y".

#include <vector>

#include "core/flat_diagram.h"

namespace blocksim {

// `sources[leaf][input]` is the output feeding each input (connection_resolver.h).
std::vector<LeafOutput> ExecutionOrder(const FlatDiagram& flat,
                                       const std::vector<std::vector<LeafOutput>>& sources);

}  // namespace blocksim
