#include "core/block_registry.h"

#include <algorithm>
#include <cctype>
#include <utility>

#include "core/base/join_names.h"

namespace blocksim {
namespace {

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool FitsKind(const ParameterValue& value, ParameterKind kind) {
  switch (kind) {
    case ParameterKind::kText:
      return std::holds_alternative<std::string>(value);
    case ParameterKind::kVector:
      return std::holds_alternative<double>(value) ||
             std::holds_alternative<std::vector<double>>(value);
    case ParameterKind::kSeed:
      return std::holds_alternative<std::uint64_t>(value) || std::holds_alternative<double>(value);
    case ParameterKind::kNumber:
    case ParameterKind::kInteger: {
      if (!std::holds_alternative<double>(value) &&
          !std::holds_alternative<std::vector<double>>(value)) {
        return false;
      }
      if (const auto* vector = std::get_if<std::vector<double>>(&value)) {
        return vector->size() == 1;
      }
      return true;
    }
  }
  return false;
}

}  // namespace

void BlockRegistry::Add(BlockType type) {
  if (Find(type.name)) throw std::logic_error("block type '" + type.name + "' added twice");
  types_.push_back(std::make_shared<const BlockType>(std::move(type)));
}

const BlockType* BlockRegistry::Find(const std::string& name) const { return Share(name).get(); }

std::shared_ptr<const BlockType> BlockRegistry::Share(const std::string& name) const {
  for (const auto& type : types_) {
    if (type->name == name) return type;
  }
  return nullptr;
}

std::vector<const BlockType*> BlockRegistry::All() const {
  std::vector<const BlockType*> all;
  for (const auto& type : types_) all.push_back(type.get());
  std::sort(all.begin(), all.end(), [](const BlockType* a, const BlockType* b) {
    return std::pair(a->category, a->name) < std::pair(b->category, b->name);
  });
  return all;
}

std::string BlockRegistry::ClosestName(const std::string& name) const {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const auto& type : types_) {
    const size_t distance = EditDistance(name, type->name);
    if (distance < best_distance) {
      best_distance = distance;
      best = type->name;
    }
  }
  return best;
}

Parameters BlockRegistry::Complete(const BlockType& type, const Parameters& given) {
  for (const auto& [name, value] : given.entries()) {
    const ParameterSpec& spec = type.Parameter(name);
    if (!FitsKind(value, spec.kind)) {
      throw ParameterError(name, "parameter '" + name + "' of " + type.name + " must be a " +
                                     ToString(spec.kind) + ", got " + ToString(value));
    }
  }
  Parameters complete;
  for (const ParameterSpec& spec : type.parameters) {
    if (given.Has(spec.name)) {
      for (const auto& [name, value] : given.entries()) {
        if (name == spec.name) complete.Set(name, value);
      }
    } else if (spec.default_value) {
      complete.Set(spec.name, *spec.default_value);
    } else {
      throw ParameterError(spec.name,
                           type.name + " needs parameter '" + spec.name + "' (" + spec.help + ")");
    }
    // Whole numbers only, and seeds exact.
    if (spec.kind == ParameterKind::kInteger) complete.GetInteger(spec.name);
    if (spec.kind == ParameterKind::kSeed) complete.Set(spec.name, complete.GetSeed(spec.name));
  }
  return complete;
}

std::unique_ptr<Block> BlockRegistry::Make(const std::string& type_name,
                                           const Parameters& given) const {
  return MakeWithRecipe(type_name, given).block;
}

const BlockType& BlockRegistry::Type(const std::string& name) const {
  if (const BlockType* type = Find(name)) return *type;
  const std::string closest = ClosestName(name);
  throw CompileError({}, "unknown block type '" + name + "'" +
                             (closest.empty() ? "" : " (did you mean '" + closest + "'?)"));
}

BlockRegistry::Made BlockRegistry::MakeWithRecipe(const std::string& type_name,
                                                  const Parameters& given) const {
  std::shared_ptr<const BlockType> type = Share(Type(type_name).name);
  Parameters complete = Complete(*type, given);
  std::unique_ptr<Block> block = type->make(complete);
  return {std::move(block), {std::move(type), std::move(complete)}};
}

}  // namespace blocksim
