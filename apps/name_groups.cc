#include "apps/name_groups.h"

#include <algorithm>
#include <cstddef>

namespace blocksim {
namespace {

std::vector<std::string> SplitWords(const std::string& name) {
  std::vector<std::string> words;
  size_t start = 0;
  for (size_t end = name.find('_'); end != std::string::npos; end = name.find('_', start)) {
    words.push_back(name.substr(start, end - start));
    start = end + 1;
  }
  words.push_back(name.substr(start));
  return words;
}

std::string JoinWords(const std::vector<std::string>& words, const std::string& separator) {
  std::string joined;
  for (const std::string& word : words) {
    if (!joined.empty()) joined += separator;
    joined += word;
  }
  return joined;
}

// How many of `all` equal `words` everywhere but at `position`.
int CountFits(const std::vector<std::vector<std::string>>& all,
              const std::vector<std::string>& words, size_t position) {
  return static_cast<int>(std::count_if(all.begin(), all.end(), [&](const auto& other) {
    if (other.size() != words.size()) return false;
    for (size_t i = 0; i < words.size(); ++i) {
      if (i != position && other[i] != words[i]) return false;
    }
    return true;
  }));
}

}  // namespace

std::string NameGroup::Words(const std::string& separator) const {
  std::vector<std::string> words = SplitWords(pattern);
  std::erase(words, "*");
  return JoinWords(words, separator);
}

std::vector<NameGroup> GroupNames(const std::vector<std::string>& names) {
  std::vector<std::vector<std::string>> words;
  for (const std::string& name : names) words.push_back(SplitWords(name));

  std::vector<NameGroup> groups;
  for (size_t n = 0; n < names.size(); ++n) {
    int best_fits = 1;
    size_t best_position = 0;
    // A one-word name has no other word to share with a partner: it stands alone.
    for (size_t i = 0; i < words[n].size() && words[n].size() > 1; ++i) {
      const int fits = CountFits(words, words[n], i);
      if (fits >= best_fits && fits > 1) {
        best_fits = fits;
        best_position = i;
      }
    }
    std::vector<std::string> pattern = words[n];
    std::string label = names[n];
    if (best_fits > 1) {
      label = pattern[best_position];
      pattern[best_position] = "*";
    }
    const std::string key = JoinWords(pattern, "_");
    auto group = std::find_if(groups.begin(), groups.end(),
                              [&](const NameGroup& g) { return g.pattern == key; });
    if (group == groups.end()) group = groups.insert(groups.end(), NameGroup{.pattern = key});
    group->names.push_back(names[n]);
    group->labels.push_back(label);
  }
  // A pattern that only one name chose (the others fitting it preferred another) stands alone.
  for (NameGroup& group : groups) {
    if (group.names.size() == 1) group.pattern = group.labels[0] = group.names[0];
  }
  return groups;
}

}  // namespace blocksim
