#pragma once
// The syntax of port references. A name (of a block or a port) is non-empty and holds no '.',
// '/' or blank. A connection end is "block.port", or inside a model a bare name: one of the
// model's own ports. A logged signal is a block's full name and a port: "motor.y",
// "ctrl/eso.xhat", or a model block's outport "ctrl.u".

#include <optional>
#include <string>
#include <string_view>

namespace blocksim {

// What is wrong with `reference`, or nothing when its syntax is right.
std::optional<std::string> CheckConnectionEnd(std::string_view reference, bool in_model);
std::optional<std::string> CheckSignalReference(std::string_view reference);

}  // namespace blocksim
