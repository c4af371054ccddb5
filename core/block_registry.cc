#include "core/block_registry.h"

#include <algorithm>
#include <cctype>
#include <tuple>

#include "core/join_names.h"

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
    case ParameterKind::kText: return std::holds_alternative<std::string>(value);
    case ParameterKind::kVector: return !std::holds_alternative<std::string>(value);
    case ParameterKind::kNumber:
    case ParameterKind::kInteger: {
      if (std::holds_alternative<std::string>(value)) return false;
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
  types_.push_back(std::move(type));
}

const BlockType* BlockRegistry::Find(const std::string& name) const {
  for (const BlockType& type : types_) {
    if (type.name == name) return &type;
  }
  return nullptr;
}

std::vector<const BlockType*> BlockRegistry::All() const {
  std::vector<const BlockType*> all;
  for (const BlockType& type : types_) all.push_back(&type);
  std::sort(all.begin(), all.end(), [](const BlockType* a, const BlockType* b) {
    return std::tie(a->category, a->name) < std::tie(b->category, b->name);
  });
  return all;
}

std::string BlockRegistry::ClosestName(const std::string& name) const {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const BlockType& type : types_) {
    const size_t distance = EditDistance(name, type.name);
    if (distance < best_distance) {
      best_distance = distance;
      best = type.name;
    }
  }
  return best;
}

Parameters BlockRegistry::Complete(const BlockType& type, const Parameters& given) {
  for (const auto& [name, value] : given.entries()) {
    const auto spec = std::find_if(type.parameters.begin(), type.parameters.end(),
                                   // clang 14 cannot capture a structured binding.
                                   [&key = name](const ParameterSpec& s) { return s.name == key; });
    if (spec == type.parameters.end()) {
      throw ParameterError(name, type.name + " has no parameter '" + name + "' (its parameters: " +
                                     JoinNames(type.parameters, &ParameterSpec::name) + ")");
    }
    if (!FitsKind(value, spec->kind)) {
      throw ParameterError(name, "parameter '" + name + "' of " + type.name + " must be a " +
                                     ToString(spec->kind) + ", got " + ToString(value));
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
      throw ParameterError(spec.name, type.name + " needs parameter '" + spec.name + "' (" +
                                          spec.help + ")");
    }
    if (spec.kind == ParameterKind::kInteger) complete.GetInteger(spec.name);  // whole numbers only
  }
  return complete;
}

std::unique_ptr<Block> BlockRegistry::Make(const std::string& type_name,
                                           const Parameters& given) const {
  const BlockType* type = Find(type_name);
  if (!type) {
    throw CompileError({}, "unknown block type '" + type_name + "' (did you mean '" +
                               ClosestName(type_name) + "'?)");
  }
  return type->make(Complete(*type, given));
}

}  // namespace blocksim
