#include "core/parameters.h"

#include <cmath>

#include "core/base/numbers.h"

namespace blocksim {

const char* ToString(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::kNumber:
      return "number";
    case ParameterKind::kInteger:
      return "integer";
    case ParameterKind::kVector:
      return "vector";
    case ParameterKind::kText:
      return "text";
    case ParameterKind::kSeed:
      return "seed";
  }
  return "?";
}

Parameters::Parameters(std::initializer_list<std::pair<const std::string, ParameterValue>> values) {
  for (const auto& [name, value] : values) Set(name, value);
}

void Parameters::Set(const std::string& name, ParameterValue value) {
  for (auto& entry : values_) {
    if (entry.first == name) {
      entry.second = std::move(value);
      return;
    }
  }
  values_.emplace_back(name, std::move(value));
}

bool Parameters::Has(const std::string& name) const {
  for (const auto& entry : values_) {
    if (entry.first == name) return true;
  }
  return false;
}

const ParameterValue& Parameters::Get(const std::string& name) const {
  for (const auto& entry : values_) {
    if (entry.first == name) return entry.second;
  }
  throw ParameterError(name, "parameter '" + name + "' is not set");
}

double Parameters::GetNumber(const std::string& name) const {
  const ParameterValue& value = Get(name);
  if (const double* number = std::get_if<double>(&value)) return *number;
  if (const auto* vector = std::get_if<std::vector<double>>(&value);
      vector && vector->size() == 1) {
    return vector->front();
  }
  throw ParameterError(name, "parameter '" + name + "' must be a number, got " + ToString(value));
}

int Parameters::GetInteger(const std::string& name) const {
  const double number = GetNumber(name);
  if (std::floor(number) != number || std::abs(number) > 1e9) {
    throw ParameterError(name, "parameter '" + name + "' must be a whole number, got " +
                                   ToString(ParameterValue{number}));
  }
  return static_cast<int>(number);
}

std::vector<double> Parameters::GetVector(const std::string& name) const {
  const ParameterValue& value = Get(name);
  if (const double* number = std::get_if<double>(&value)) return {*number};
  if (const auto* vector = std::get_if<std::vector<double>>(&value)) return *vector;
  throw ParameterError(
      name, "parameter '" + name + "' must be a list of numbers, got " + ToString(value));
}

const std::string& Parameters::GetText(const std::string& name) const {
  const ParameterValue& value = Get(name);
  if (const auto* text = std::get_if<std::string>(&value)) return *text;
  throw ParameterError(name, "parameter '" + name + "' must be text, got " + ToString(value));
}

std::uint64_t Parameters::GetSeed(const std::string& name) const {
  const ParameterValue& value = Get(name);
  if (const auto* seed = std::get_if<std::uint64_t>(&value)) return *seed;
  if (const double* number = std::get_if<double>(&value)) {
    // Below 2^53 every whole double is exact, so the seed is the number written.
    if (*number >= 0 && *number < 9007199254740992.0 && std::floor(*number) == *number) {
      return static_cast<std::uint64_t>(*number);
    }
  }
  throw ParameterError(name, "parameter '" + name +
                                 "' must be a seed, a whole number from 0 to 2^64-1, got " +
                                 ToString(value));
}

std::string ToString(const ParameterValue& value) {
  if (const auto* seed = std::get_if<std::uint64_t>(&value)) return std::to_string(*seed);
  if (const double* number = std::get_if<double>(&value)) return FormatNumber(*number);
  if (const auto* vector = std::get_if<std::vector<double>>(&value)) {
    std::string text = "[";
    for (size_t i = 0; i < vector->size(); ++i) {
      text += (i ? " " : "") + FormatNumber((*vector)[i]);
    }
    return text + "]";
  }
  return '"' + std::get<std::string>(value) + '"';
}

}  // namespace blocksim
