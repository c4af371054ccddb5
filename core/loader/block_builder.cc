#include "core/loader/block_builder.h"

#include <algorithm>
#include <filesystem>

#include "core/base/join_names.h"
#include "core/loader/seed.h"

namespace blocksim {
namespace {

ParameterValue Evaluate(const ParameterSpec& spec, const Argument& argument, const Scope& scope,
                        const Origin& origin, const std::string& what, const std::string& folder) {
  switch (spec.kind) {
    case ParameterKind::kText:
      // An absolute path stays as it is (operator/ keeps it); an empty one stays empty.
      if (spec.path && !argument.text.empty()) {
        return (std::filesystem::path(folder) / argument.text).lexically_normal().string();
      }
      return argument.text;
    case ParameterKind::kVector:
      return EvaluateVector(argument.text, scope, origin, what);
    case ParameterKind::kSeed:
      // A literal seed is read exactly over the whole 64-bit range; an expression (a model
      // parameter) must come to a whole number, which the registry checks.
      if (const auto seed = ParseSeed(argument.text)) return *seed;
      break;
    case ParameterKind::kNumber:
    case ParameterKind::kInteger:
      break;
  }
  return EvaluateNumber(argument.text, scope, origin, what);
}

}  // namespace

BuiltBlock BuildBlock(const BlockSpec& spec, const std::string& full_name, const Scope& scope,
                      const BlockRegistry& registry, std::uint64_t run_seed,
                      const std::string& folder) {
  const std::string block = "block '" + full_name + "'";
  // The registry's and the type's errors, at the block's element.
  const BlockType* type = nullptr;
  Parameters given;
  try {
    type = &registry.Type(spec.type);
    for (const Argument& argument : spec.arguments) {
      given.Set(argument.name,
                Evaluate(type->Parameter(argument.name), argument, scope, spec.origin,
                         block + ": parameter '" + argument.name + "'", folder));
    }
  } catch (const ParameterError& e) {
    if (!e.origin().where.empty()) throw;
    throw ParameterError(e.parameter(), block + ": " + e.message(), spec.origin);
  } catch (const CompileError& e) {
    throw Error(spec.origin, block + ": " + e.message());
  }
  for (const ParameterSpec& parameter : type->parameters) {
    if (parameter.kind == ParameterKind::kSeed && !given.Has(parameter.name)) {
      given.Set(parameter.name, DeriveBlockSeed(run_seed, full_name + "." + parameter.name));
    }
  }
  try {
    BlockRegistry::Made made = registry.MakeWithRecipe(type->name, given);
    BlockInstance instance{full_name, type->name, made.recipe.parameters, spec.origin};
    return {std::move(made.block), std::move(made.recipe), std::move(instance)};
  } catch (const ParameterError& e) {
    throw ParameterError(e.parameter(), block + ": " + e.message(), spec.origin);
  } catch (const Error& e) {
    throw Error(spec.origin, block + ": " + e.message());
  } catch (const std::exception& e) {
    throw Error(spec.origin, block + " (" + type->name + "): " + e.what());
  }
}

}  // namespace blocksim
