#include "core/loader/output_names.h"

#include <algorithm>

#include "core/base/errors.h"
#include "core/loader/element_rules.h"

namespace blocksim {
namespace {

bool IsControl(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

}  // namespace

std::optional<std::string> FileNameProblem(std::string_view name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is '" + std::string(name) + "', not a name";
  if (name.find_first_of("/\\") != std::string_view::npos) {
    return "holds a path separator ('/' or '\\'); it must be a plain name";
  }
  if (std::any_of(name.begin(), name.end(), IsControl)) return "holds a control character";
  return std::nullopt;
}

std::optional<std::string> RelativePathProblem(std::string_view path) {
  if (path.starts_with('/')) return "is an absolute path; it must be relative to the output folder";
  size_t start = 0;
  while (true) {
    const size_t slash = path.find('/', start);
    const std::string_view part = path.substr(start, slash - start);
    if (part == "..") return "climbs out of the output folder with '..'";
    if (const auto problem = FileNameProblem(part)) {
      return part.empty() ? "has an empty part between '/'" : "has a part that " + *problem;
    }
    if (slash == std::string_view::npos) return std::nullopt;
    start = slash + 1;
  }
}

std::optional<std::string> ColumnNameProblem(std::string_view name) {
  if (name.empty()) return "is empty";
  if (name == "time") return "is 'time', the name of signals.csv's first column";
  if (name.find_first_of(",\"") != std::string_view::npos) {
    return "holds a comma or a quote, which would split the CSV header";
  }
  if (std::any_of(name.begin(), name.end(), IsControl)) {
    return "holds a control character (a newline would split the CSV header)";
  }
  return std::nullopt;
}

void ThrowIfProblem(const XmlElement& element, std::string_view attribute, std::string_view value,
                    const std::optional<std::string>& problem) {
  if (!problem) return;
  throw Error(element.origin,
              DescribeAttribute(element, attribute) + " '" + std::string(value) + "' " + *problem);
}

}  // namespace blocksim
