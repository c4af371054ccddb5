#include "core/loader/xml_source.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/base/input_file.h"

namespace blocksim {

namespace {

// A diagram is kilobytes; a pipe from /dev/zero would never end.
constexpr std::size_t kMaxStandardInputBytes = std::size_t{64} << 20;

XmlSource ReadStandardInput() {
  std::string text;
  char buffer[1 << 16];
  while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
    if (text.size() > kMaxStandardInputBytes) {
      throw Error({XmlSource::kStandardInputName},
                  "the standard input holds more than " +
                      std::to_string(kMaxStandardInputBytes >> 20) + " MiB; not a diagram");
    }
  }
  if (std::cin.bad())
    throw Error({XmlSource::kStandardInputName}, "cannot read the standard input");
  return XmlSource(XmlSource::kStandardInputName, std::move(text));
}

}  // namespace

XmlSource XmlSource::Read(const std::string& path) {
  if (path == kStandardInput) return ReadStandardInput();
  RequireRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path}, "cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error({path}, "cannot read '" + path + "'");
  return XmlSource(path, std::move(text).str());
}

XmlSource::XmlSource(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
}

Origin XmlSource::At(std::ptrdiff_t offset) const {
  const std::size_t end =
      std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(offset, 0)), text_.size());
  const auto next_line = std::upper_bound(line_starts_.begin(), line_starts_.end(), end);
  const std::size_t line = static_cast<std::size_t>(next_line - line_starts_.begin());
  std::size_t column = 1;
  for (std::size_t i = line_starts_[line - 1]; i < end; ++i) {
    // UTF-8 continuation bytes (10xxxxxx) belong to the character before them.
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
  }
  return {path_ + ":" + std::to_string(line) + ":" + std::to_string(column)};
}

}  // namespace blocksim
