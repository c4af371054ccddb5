#include "core/connection_resolver.h"

#include <algorithm>
#include <map>
#include <optional>

#include "core/base/errors.h"
#include "core/base/join_names.h"

namespace blocksim {
namespace {

// A subsystem boundary port as a routing point: "ctrl" + "r".
struct BoundaryKey {
  std::string subsystem;  // full path of the subsystem ("" for the top level)
  std::string port;
  bool inport = true;
  auto operator<=>(const BoundaryKey&) const = default;
};

// What drives a leaf input or a boundary: a leaf output or another boundary.
struct Driver {
  std::optional<LeafOutput> leaf;
  std::optional<BoundaryKey> boundary;
  std::string text;  // the reference as written, for messages
  Origin origin;     // the <connect> that made it
};

std::string PortList(const Block& block, bool outputs) {
  std::string list;
  const int count = outputs ? block.num_outputs() : block.num_inputs();
  for (int i = 0; i < count; ++i) {
    list += (i ? ", " : "") + (outputs ? block.output_port(i).name : block.input_port(i).name);
  }
  return list.empty() ? "none" : list;
}

std::string BoundaryList(const std::vector<Diagram::Boundary>& ports) {
  return JoinNames(ports, &Diagram::Boundary::name);
}

bool HasBoundary(const std::vector<Diagram::Boundary>& ports, const std::string& name) {
  return std::any_of(ports.begin(), ports.end(),
                     [&](const Diagram::Boundary& b) { return b.name == name; });
}

// Splits "block.port" at the last '.'; a bare name has an empty block.
std::pair<std::string, std::string> SplitReference(const std::string& reference) {
  const auto dot = reference.rfind('.');
  if (dot == std::string::npos) return {"", reference};
  return {reference.substr(0, dot), reference.substr(dot + 1)};
}

bool UnitsMatch(const std::string& a, const std::string& b) {
  return a.empty() || b.empty() || a == b;
}

[[noreturn]] void Fail(const Origin& origin, const std::string& message) {
  throw CompileError(origin, message);
}

class Resolver {
 public:
  explicit Resolver(const FlatDiagram& flat) : flat_(flat) {}

  ResolvedConnections Resolve() {
    for (const auto& [path, diagram] : flat_.post_order) {
      for (const Diagram::Connection& connection : diagram->connections()) {
        AddConnection(*diagram, path, connection);
      }
    }
    ResolvedConnections resolved;
    resolved.sources = ResolveInputs();
    for (const auto& [key, driver] : boundary_drivers_) {
      if (key.inport || key.subsystem.empty()) continue;
      resolved.outports.emplace_back(key.subsystem + "." + key.port,
                                     Follow(driver, key.subsystem + "." + key.port));
    }
    return resolved;
  }

 private:
  const Diagram* SubsystemAt(const std::string& full_name) const {
    if (full_name.empty()) return nullptr;
    const auto it = flat_.scopes.find(full_name);
    return it == flat_.scopes.end() ? nullptr : it->second;
  }

  const Block* LeafAt(const std::string& full_name, int& index) const {
    const auto it = flat_.leaf_index.find(full_name);
    if (it == flat_.leaf_index.end()) return nullptr;
    index = it->second;
    return flat_.leaves[index].block;
  }

  // The source end of a connection written in the diagram at `path`.
  Driver ResolveSource(const Diagram& diagram, const std::string& path,
                       const Diagram::Connection& connection) const {
    const auto [block_name, port] = SplitReference(connection.from);
    Driver driver{std::nullopt, std::nullopt, connection.from, connection.origin};
    const std::string where = "connection '" + connection.from + "' -> '" + connection.to + "'";
    if (block_name.empty()) {
      if (!HasBoundary(diagram.inports(), port)) {
        Fail(connection.origin, where + ": '" + port + "' is not a block port ('block.port') " +
                                    "nor an inport of '" + diagram.name() +
                                    "' (its inports: " + BoundaryList(diagram.inports()) + ")");
      }
      driver.boundary = BoundaryKey{path, port, true};
      return driver;
    }
    const std::string full_name = JoinPath(path, block_name);
    int leaf = -1;
    if (const Block* block = LeafAt(full_name, leaf)) {
      const int index = block->FindOutput(port);
      if (index < 0) {
        Fail(connection.origin, where + ": block '" + full_name + "' (" + block->type() +
                                    ") has no output '" + port +
                                    "' (its outputs: " + PortList(*block, true) + ")");
      }
      driver.leaf = LeafOutput{leaf, index};
      return driver;
    }
    if (const Diagram* subsystem = SubsystemAt(full_name)) {
      if (!HasBoundary(subsystem->outports(), port)) {
        Fail(connection.origin, where + ": subsystem '" + full_name + "' has no outport '" + port +
                                    "' (its outports: " + BoundaryList(subsystem->outports()) +
                                    ")");
      }
      driver.boundary = BoundaryKey{full_name, port, false};
      return driver;
    }
    Fail(connection.origin, where + ": no block '" + block_name + "' in '" + diagram.name() + "'");
  }

  void AddConnection(const Diagram& diagram, const std::string& path,
                     const Diagram::Connection& connection) {
    Driver driver = ResolveSource(diagram, path, connection);
    const auto [block_name, port] = SplitReference(connection.to);
    const std::string where = "connection '" + connection.from + "' -> '" + connection.to + "'";
    if (block_name.empty()) {
      if (!HasBoundary(diagram.outports(), port)) {
        Fail(connection.origin, where + ": '" + port + "' is not a block port ('block.port') " +
                                    "nor an outport of '" + diagram.name() +
                                    "' (its outports: " + BoundaryList(diagram.outports()) + ")");
      }
      Drive(BoundaryKey{path, port, false}, std::move(driver), connection.to);
      return;
    }
    const std::string full_name = JoinPath(path, block_name);
    int leaf = -1;
    if (const Block* block = LeafAt(full_name, leaf)) {
      const int index = block->FindInput(port);
      if (index < 0) {
        Fail(connection.origin, where + ": block '" + full_name + "' (" + block->type() +
                                    ") has no input '" + port +
                                    "' (its inputs: " + PortList(*block, false) + ")");
      }
      const auto [existing, inserted] = input_drivers_.try_emplace({leaf, index}, driver);
      if (!inserted) {
        Fail(connection.origin, "input '" + full_name + "." + port + "' is fed twice: by '" +
                                    existing->second.text + "' (" + existing->second.origin.where +
                                    ") and by '" + connection.from + "'");
      }
      return;
    }
    if (const Diagram* subsystem = SubsystemAt(full_name)) {
      if (!HasBoundary(subsystem->inports(), port)) {
        Fail(connection.origin, where + ": subsystem '" + full_name + "' has no inport '" + port +
                                    "' (its inports: " + BoundaryList(subsystem->inports()) + ")");
      }
      Drive(BoundaryKey{full_name, port, true}, std::move(driver), connection.to);
      return;
    }
    Fail(connection.origin, where + ": no block '" + block_name + "' in '" + diagram.name() + "'");
  }

  void Drive(const BoundaryKey& key, Driver driver, const std::string& written) {
    auto [it, inserted] = boundary_drivers_.try_emplace(key, driver);
    if (!inserted) {
      Fail(driver.origin, "'" + written + "' is fed twice: by '" + it->second.text + "' (" +
                              it->second.origin.where + ") and by '" + driver.text + "'");
    }
  }

  // Follows boundaries until a leaf output; `hops` guards against a boundary that feeds itself.
  LeafOutput Follow(const Driver& driver, const std::string& consumer) const {
    const Driver* current = &driver;
    for (size_t hops = 0; hops <= boundary_drivers_.size(); ++hops) {
      if (current->leaf) return *current->leaf;
      const BoundaryKey& key = *current->boundary;
      const auto it = boundary_drivers_.find(key);
      if (it == boundary_drivers_.end()) {
        const std::string kind = key.inport ? "inport" : "outport";
        const std::string owner =
            key.subsystem.empty() ? "the top-level diagram" : "subsystem '" + key.subsystem + "'";
        const auto origin = flat_.subsystem_origin.find(key.subsystem);
        Fail(origin == flat_.subsystem_origin.end() ? current->origin : origin->second,
             kind + " '" + key.port + "' of " + owner + " is not connected (it feeds '" + consumer +
                 "')");
      }
      current = &it->second;
    }
    Fail(driver.origin, "'" + consumer + "' is fed by a loop of subsystem ports");
  }

  std::vector<std::vector<LeafOutput>> ResolveInputs() const {
    std::vector<std::vector<LeafOutput>> sources(flat_.leaves.size());
    for (size_t index = 0; index < flat_.leaves.size(); ++index) {
      const FlatLeaf& leaf = flat_.leaves[index];
      const Block& block = *leaf.block;
      for (int port = 0; port < block.num_inputs(); ++port) {
        const InputPort& input = block.input_port(port);
        const std::string consumer = leaf.name + "." + input.name;
        const auto it = input_drivers_.find({static_cast<int>(index), port});
        if (it == input_drivers_.end()) {
          Fail(leaf.origin, "input '" + consumer + "' of block '" + leaf.name + "' (" +
                                block.type() + ") is not connected");
        }
        const Driver& driver = it->second;
        const LeafOutput source = Follow(driver, consumer);
        const FlatLeaf& from = flat_.leaves[source.leaf];
        const OutputPort& output = from.block->output_port(source.port);
        const std::string producer = from.name + "." + output.name;
        if (output.width != input.width) {
          Fail(driver.origin, "width mismatch: '" + producer + "' has width " +
                                  std::to_string(output.width) + " but '" + consumer +
                                  "' has width " + std::to_string(input.width));
        }
        if (!UnitsMatch(output.unit, input.unit)) {
          Fail(driver.origin, "unit mismatch: '" + producer + "' is in '" + output.unit +
                                  "' but '" + consumer + "' expects '" + input.unit + "'");
        }
        sources[index].push_back(source);
      }
    }
    return sources;
  }

  const FlatDiagram& flat_;
  std::map<std::pair<int, int>, Driver> input_drivers_;  // (leaf, input) -> its one driver
  std::map<BoundaryKey, Driver> boundary_drivers_;
};

}  // namespace

ResolvedConnections ResolveConnections(const FlatDiagram& flat) { return Resolver(flat).Resolve(); }

}  // namespace blocksim
