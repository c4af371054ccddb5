#pragma once
// The text of one XML file, kept for the whole load so that byte offsets reported by the XML
// parser can be turned into "file:line:column" origins.

#include <cstddef>
#include <string>
#include <vector>

#include "core/base/errors.h"

namespace blocksim {

class XmlSource {
 public:
  // The path that reads the standard input, and the name its origins then carry. Its relative
  // includes resolve against the working directory, as that name has no folder.
  static constexpr char kStandardInput[] = "-";
  static constexpr char kStandardInputName[] = "<stdin>";

  // Reads `path` (kStandardInput: the standard input, up to 64 MiB); throws Error (origin: the
  // path) when it cannot be read.
  static XmlSource Read(const std::string& path);
  XmlSource(std::string path, std::string text);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }

  // Lines and columns count from 1; a column counts characters, not the bytes of their UTF-8
  // encoding. An offset past the end maps to the position just after the last character.
  Origin At(std::ptrdiff_t offset) const;

 private:
  std::string path_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

}  // namespace blocksim
