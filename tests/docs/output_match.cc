#include "tests/docs/output_match.h"

#include <regex>
#include <sstream>
#include <vector>

namespace blocksim::docs_test {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line.erase(line.find_last_not_of(" \t\r") + 1);
    lines.push_back(line);
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

std::string Escaped(const std::string& literal) {
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(literal, special, R"(\$&)");
}

// The shown line as a regex: literal, except where `varies` matches it.
std::regex LinePattern(const std::string& shown, const std::string& varies) {
  const std::regex variable(varies);
  std::string pattern;
  std::size_t done = 0;
  for (auto it = std::sregex_iterator(shown.begin(), shown.end(), variable);
       it != std::sregex_iterator(); ++it) {
    pattern += Escaped(shown.substr(done, it->position() - done)) + "(?:" + varies + ")";
    done = it->position() + it->length();
  }
  return std::regex(pattern + Escaped(shown.substr(done)));
}

bool Match(const std::vector<std::string>& shown, std::size_t i,
           const std::vector<std::string>& actual, std::size_t j, const std::string& varies) {
  if (i == shown.size()) return j == actual.size();
  if (shown[i] == "...") {
    for (std::size_t k = j; k <= actual.size(); ++k) {
      if (Match(shown, i + 1, actual, k, varies)) return true;
    }
    return false;
  }
  if (j == actual.size()) return false;
  const bool same = varies.empty() ? actual[j] == shown[i]
                                   : std::regex_match(actual[j], LinePattern(shown[i], varies));
  return same && Match(shown, i + 1, actual, j + 1, varies);
}

}  // namespace

bool OutputMatches(const std::string& shown, const std::string& actual, const std::string& varies) {
  return Match(Lines(shown), 0, Lines(actual), 0, varies);
}

}  // namespace blocksim::docs_test
