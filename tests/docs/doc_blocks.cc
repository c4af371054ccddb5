#include "tests/docs/doc_blocks.h"

#include <algorithm>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace blocksim::docs_test {
namespace {

const std::regex kComment(R"(^\s*<!--\s*(.*?)\s*-->\s*$)");
const std::regex kFence(R"(^(\s*)```\s*([A-Za-z0-9_+-]*)\s*$)");

// The text after `prefix` when `text` starts with it.
bool After(const std::string& text, const std::string& prefix, std::string& rest) {
  if (text.rfind(prefix, 0) != 0) return false;
  rest = text.substr(prefix.size());
  rest.erase(0, rest.find_first_not_of(' '));
  return true;
}

Marker WithArgument(MarkerKind kind, const std::string& argument, const std::string& comment) {
  if (argument.empty()) throw std::runtime_error("marker '" + comment + "' needs its argument");
  return {kind, argument, ""};
}

}  // namespace

std::string Where(const DocBlock& block) { return block.file + ":" + std::to_string(block.line); }

Marker ParseMarker(const std::string& comment) {
  std::string rest;
  if (After(comment, "not run:", rest)) return WithArgument(MarkerKind::kNotRun, rest, comment);
  if (After(comment, "illustrative:", rest)) {
    return WithArgument(MarkerKind::kIllustrative, rest, comment);
  }
  if (After(comment, "copy of", rest)) return WithArgument(MarkerKind::kCopyOf, rest, comment);
  if (After(comment, "excerpt of", rest)) {
    return WithArgument(MarkerKind::kExcerptOf, rest, comment);
  }
  if (After(comment, "save as", rest)) return WithArgument(MarkerKind::kSaveAs, rest, comment);
  if (comment == "fragment") return {MarkerKind::kFragment, "", ""};
  std::smatch match;
  if (std::regex_match(comment, match, std::regex(R"(exit ([0-9]+))"))) {
    return {MarkerKind::kExit, match[1], ""};
  }
  if (comment == "output") return {MarkerKind::kOutput, "", ""};
  if (std::regex_match(comment, match, std::regex(R"re(output varies="(.+)")re"))) {
    static_cast<void>(std::regex(match[1].str()));  // throws std::regex_error for a bad pattern
    return {MarkerKind::kOutput, "", match[1]};
  }
  throw std::runtime_error("unknown marker '" + comment + "' (see docs/README.md)");
}

std::vector<DocBlock> ExtractBlocks(const std::string& file, const std::string& markdown) {
  std::vector<DocBlock> blocks;
  std::istringstream lines(markdown);
  std::string line, previous;
  int number = 0;
  DocBlock* open = nullptr;
  std::size_t indent = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::smatch match;
    if (open) {
      if (std::regex_match(line, match, kFence) && match[2].length() == 0) {
        open = nullptr;
      } else {
        // Lines of a block inside a list item carry the item's indentation.
        const std::size_t blank = line.find_first_not_of(' ');
        open->text += line.substr(std::min({indent, blank, line.size()})) + "\n";
      }
    } else if (std::regex_match(line, match, kFence)) {
      DocBlock block{file, number, match[2], {}, ""};
      std::smatch comment;
      if (std::regex_match(previous, comment, kComment)) {
        try {
          block.marker = ParseMarker(comment[1]);
        } catch (const std::exception& error) {
          throw std::runtime_error(file + ":" + std::to_string(number - 1) + ": " + error.what());
        }
      }
      indent = match[1].length();
      open = &blocks.emplace_back(std::move(block));
    }
    previous = line;
  }
  if (open) throw std::runtime_error(Where(*open) + ": the block is never closed");
  return blocks;
}

}  // namespace blocksim::docs_test
