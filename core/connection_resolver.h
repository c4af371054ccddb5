#pragma once
// Connection resolution: follows every connection of a flattened diagram through subsystem
// inports and outports to the leaf output that drives it, and checks the wiring, naming blocks
// and ports and pointing at the origin of the connection or block at fault: unknown blocks and
// ports (listing those that exist), inputs or subsystem ports fed twice, unconnected inputs and
// subsystem ports, width and unit mismatches (an empty unit matches any unit).

#include <string>
#include <utility>
#include <vector>

#include "core/flat_diagram.h"

namespace blocksim {

struct ResolvedConnections {
  // sources[leaf][input]: the leaf output feeding that input.
  std::vector<std::vector<LeafOutput>> sources;
  // Every subsystem outport ("ctrl.u") and the leaf output behind it.
  std::vector<std::pair<std::string, LeafOutput>> outports;
};

// Throws CompileError.
ResolvedConnections ResolveConnections(const FlatDiagram& flat);

}  // namespace blocksim
