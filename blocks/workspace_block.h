#pragma once
// A block that remembers more than its state between major steps (a delay's history, a relay's
// side, a quantizer's level) in a workspace of its own type (core/block.h). The block names that
// type and its constructor's arguments once, in its constructor, and keeps the type private to
// its source file; every run gets a fresh one. The block changes it in AdvanceMajorStep only.

#include <functional>
#include <memory>
#include <string>
#include <type_traits>

#include "core/block.h"

namespace blocksim {

class WorkspaceBlock : public Block {
 public:
  std::unique_ptr<Workspace> MakeWorkspace() const final { return make_workspace_(); }

 protected:
  // Each run's workspace is Memory(arguments...).
  template <class Memory, class... Arguments>
  WorkspaceBlock(std::string type, std::type_identity<Memory>, Arguments... arguments)
      : Block(std::move(type)), make_workspace_([arguments...]() -> std::unique_ptr<Workspace> {
          return std::make_unique<Memory>(arguments...);
        }) {}

 private:
  std::function<std::unique_ptr<Workspace>()> make_workspace_;
};

}  // namespace blocksim
