#include "core/diagram.h"

namespace blocksim {

Diagram::Diagram(std::string name) : name_(std::move(name)) {}
Diagram::Diagram(Diagram&&) noexcept = default;
Diagram& Diagram::operator=(Diagram&&) noexcept = default;
Diagram::~Diagram() = default;

void Diagram::AddEntry(BlockEntry entry) {
  if (entry.name.empty() || entry.name.find_first_of("./ ") != std::string::npos) {
    throw CompileError(entry.origin, "block name '" + entry.name +
                                         "' must be non-empty and contain no '.', '/' or space");
  }
  if (block_names_.count(entry.name) > 0) {
    throw CompileError(entry.origin,
                       "duplicate block name '" + entry.name + "' in diagram '" + name_ + "'");
  }
  for (const Boundary& port : inports_) {
    if (port.name == entry.name) {
      throw CompileError(entry.origin, "block name '" + entry.name + "' is already an inport");
    }
  }
  block_names_.insert(entry.name);
  blocks_.push_back(std::move(entry));
}

Block& Diagram::Add(std::string name, std::unique_ptr<Block> block, Origin origin) {
  Block& ref = *block;
  AddEntry({std::move(name), std::move(block), nullptr, std::move(origin), std::nullopt});
  return ref;
}

Block& Diagram::Add(std::string name, std::unique_ptr<Block> block, BlockRecipe recipe,
                    Origin origin) {
  Block& ref = *block;
  AddEntry({std::move(name), std::move(block), nullptr, std::move(origin), std::move(recipe)});
  return ref;
}

Diagram& Diagram::AddSubsystem(std::string name, Diagram subsystem, Origin origin) {
  auto owned = std::make_unique<Diagram>(std::move(subsystem));
  Diagram& ref = *owned;
  AddEntry({std::move(name), nullptr, std::move(owned), std::move(origin), std::nullopt});
  return ref;
}

void Diagram::AddInport(std::string name, Origin origin) {
  for (const Boundary& port : inports_) {
    if (port.name == name) throw CompileError(origin, "duplicate inport '" + name + "'");
  }
  inports_.push_back({std::move(name), std::move(origin)});
}

void Diagram::AddOutport(std::string name, Origin origin) {
  for (const Boundary& port : outports_) {
    if (port.name == name) throw CompileError(origin, "duplicate outport '" + name + "'");
  }
  outports_.push_back({std::move(name), std::move(origin)});
}

void Diagram::Connect(std::string from, std::string to, Origin origin) {
  connections_.push_back({std::move(from), std::move(to), std::move(origin)});
}

}  // namespace blocksim
