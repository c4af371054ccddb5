#pragma once
// Block types by name: what the loader instantiates from `type="Gain"` and what `blocksim blocks`
// lists. Each type carries its documentation and parameter specifications, and the registry
// checks given parameters against them (unknown, missing, wrong kind) before a block is built.

#include <memory>
#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_recipe.h"
#include "core/block_type.h"
#include "core/parameters.h"

namespace blocksim {

class BlockRegistry {
 public:
  void Add(BlockType type);

  // nullptr when no type has that name.
  const BlockType* Find(const std::string& name) const;
  // The same; throws CompileError "unknown block type 'x' (did you mean 'y'?)".
  const BlockType& Type(const std::string& name) const;
  // The same type, shared: a block's recipe keeps its type alive beyond the registry.
  std::shared_ptr<const BlockType> Share(const std::string& name) const;
  // Every type, sorted by category then name.
  std::vector<const BlockType*> All() const;
  // The registered name nearest to `name` by edit distance, for "did you mean" messages.
  std::string ClosestName(const std::string& name) const;

  // Checks `given` against the type's specification, fills in defaults and builds the block.
  // Throws ParameterError naming the parameter, CompileError for an unknown type.
  std::unique_ptr<Block> Make(const std::string& type, const Parameters& given) const;

  // The same, with the recipe that lets a run rebuild the block with other tunable values
  // (Diagram::Add(name, block, recipe)).
  struct Made {
    std::unique_ptr<Block> block;
    BlockRecipe recipe;
  };
  Made MakeWithRecipe(const std::string& type, const Parameters& given) const;

  // Only the checking and completion part of Make.
  static Parameters Complete(const BlockType& type, const Parameters& given);

 private:
  std::vector<std::shared_ptr<const BlockType>> types_;
};

}  // namespace blocksim
