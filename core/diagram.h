#pragma once
// A diagram under construction: named blocks, nested subsystems with their own inports and
// outports, and connections from "block.port" to "block.port". Building checks nothing beyond
// names; Compile() (compiled_model.h) checks the whole and flattens it.
//
// Port references: "motor.y" names port y of block motor; inside a subsystem a bare name ("r")
// names one of the subsystem's own inports (as a source) or outports (as a destination).

#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/base/errors.h"
#include "core/block.h"
#include "core/block_recipe.h"

namespace blocksim {

class Diagram {
 public:
  explicit Diagram(std::string name);
  Diagram(Diagram&&) noexcept;
  Diagram& operator=(Diagram&&) noexcept;
  ~Diagram();

  const std::string& name() const { return name_; }

  // Adds a block under `name`; returns it for inspection. Names are unique within one diagram.
  // A block with its recipe (how the registry made it) can be tuned per run.
  Block& Add(std::string name, std::unique_ptr<Block> block, Origin origin = {});
  Block& Add(std::string name, std::unique_ptr<Block> block, BlockRecipe recipe,
             Origin origin = {});
  template <class B, class... Args>
  B& Add(std::string name, Args&&... args) {
    auto block = std::make_unique<B>(std::forward<Args>(args)...);
    B& ref = *block;
    Add(std::move(name), std::move(block), Origin{});
    return ref;
  }

  // Adds `subsystem` as one block named `name`; its inports and outports become its ports.
  Diagram& AddSubsystem(std::string name, Diagram subsystem, Origin origin = {});

  // A subsystem's own ports. Width and unit are those of whatever is connected to them.
  void AddInport(std::string name, Origin origin = {});
  void AddOutport(std::string name, Origin origin = {});

  void Connect(std::string from, std::string to, Origin origin = {});

  struct BlockEntry {
    std::string name;
    std::unique_ptr<Block> block;        // a leaf, or
    std::unique_ptr<Diagram> subsystem;  // a nested diagram
    Origin origin;
    std::optional<BlockRecipe> recipe;  // how a leaf was made, if the registry made it
  };
  struct Connection {
    std::string from;
    std::string to;
    Origin origin;
  };
  struct Boundary {
    std::string name;
    Origin origin;
  };

  const std::vector<BlockEntry>& blocks() const { return blocks_; }
  // Compilation takes the leaves out of a diagram it owns.
  std::vector<BlockEntry>& mutable_blocks() { return blocks_; }
  const std::vector<Connection>& connections() const { return connections_; }
  const std::vector<Boundary>& inports() const { return inports_; }
  const std::vector<Boundary>& outports() const { return outports_; }

 private:
  void AddEntry(BlockEntry entry);

  std::string name_;
  std::vector<BlockEntry> blocks_;
  // The blocks' names, so that a diagram of N blocks is checked for duplicates in O(N).
  std::unordered_set<std::string> block_names_;
  std::vector<Connection> connections_;
  std::vector<Boundary> inports_;
  std::vector<Boundary> outports_;
};

}  // namespace blocksim
