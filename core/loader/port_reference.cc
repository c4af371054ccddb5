#include "core/loader/port_reference.h"

#include <algorithm>

namespace blocksim {
namespace {

bool IsName(std::string_view text) {
  return !text.empty() && std::none_of(text.begin(), text.end(), [](char c) {
    return c == '.' || c == '/' || c == ' ' || c == '\t' || c == '\r' || c == '\n';
  });
}

bool IsPath(std::string_view text) {
  for (size_t slash; (slash = text.find('/')) != std::string_view::npos;) {
    if (!IsName(text.substr(0, slash))) return false;
    text.remove_prefix(slash + 1);
  }
  return IsName(text);
}

}  // namespace

std::optional<std::string> CheckConnectionEnd(std::string_view reference, bool in_model) {
  const size_t dot = reference.find('.');
  if (dot == std::string_view::npos
          ? in_model && IsName(reference)
          : IsName(reference.substr(0, dot)) && IsName(reference.substr(dot + 1))) {
    return std::nullopt;
  }
  return "bad port reference '" + std::string(reference) + "': expected 'block.port'" +
         (in_model ? " or the name of one of the model's ports" : "");
}

std::optional<std::string> CheckSignalReference(std::string_view reference) {
  const size_t dot = reference.rfind('.');
  if (dot != std::string_view::npos && IsPath(reference.substr(0, dot)) &&
      IsName(reference.substr(dot + 1))) {
    return std::nullopt;
  }
  return "bad port reference '" + std::string(reference) +
         "': expected 'block.port', with the block's full name ('ctrl/eso.xhat') inside models";
}

}  // namespace blocksim
