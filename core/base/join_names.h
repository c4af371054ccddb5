#pragma once
// Lists of names for messages: "omega0, T_ext", or "none".

#include <functional>
#include <string>

namespace blocksim {

// `text` turns an item into its name (a member pointer such as &ParameterSpec::name works).
template <class Items, class Text = std::identity>
std::string JoinNames(const Items& items, Text text = {}) {
  std::string joined;
  for (const auto& item : items) {
    if (!joined.empty()) joined += ", ";
    joined += std::string(std::invoke(text, item));
  }
  return joined.empty() ? "none" : joined;
}

}  // namespace blocksim
