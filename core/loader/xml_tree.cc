#include "core/loader/xml_tree.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <pugixml.hpp>
#include <utility>

namespace blocksim {
namespace {

// The format nests four levels deep (<diagram><figure><axes><line>). The tree is converted and
// destroyed recursively, so without a limit a file of 20,000 nested elements (60 KB) overflows
// the stack.
constexpr int kMaxDepth = 32;

bool IsBlank(std::string_view text) {
  return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

// XML 1.0's Char production: tab, newline, carriage return, and U+0020 up, less the surrogates
// and U+FFFE, U+FFFF.
bool IsXmlChar(unsigned long code) {
  return code == 0x9 || code == 0xA || code == 0xD || (code >= 0x20 && code <= 0xD7FF) ||
         (code >= 0xE000 && code <= 0xFFFD) || (code >= 0x10000 && code <= 0x10FFFF);
}

bool IsDigit(char c, int base) {
  return base == 16 ? std::isxdigit(static_cast<unsigned char>(c)) != 0
                    : std::isdigit(static_cast<unsigned char>(c)) != 0;
}

unsigned long DigitValue(char c) {
  return std::isdigit(static_cast<unsigned char>(c))
             ? static_cast<unsigned long>(c - '0')
             : static_cast<unsigned long>(std::tolower(static_cast<unsigned char>(c)) - 'a' + 10);
}

std::string CodePoint(unsigned long code) {
  char text[16];
  std::snprintf(text, sizeof text, "U+%04lX", code);
  return text;
}

// pugixml accepts characters XML forbids and passes them on: "&#0;" ends an attribute's value
// early ("3&#0;5" reads as "3"), a raw NUL byte ends the document, and control characters or
// surrogates would reach expressions and labels. Character references are only read outside
// comments, CDATA sections and processing instructions, as XML reads them.
void CheckCharacters(const XmlSource& source) {
  const std::string& text = source.text();
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && !IsXmlChar(c)) {
      throw Error(source.At(static_cast<std::ptrdiff_t>(i)),
                  "malformed XML: control character " + CodePoint(c) + " is not allowed");
    }
  }
  for (std::size_t i = 0; i < text.size(); ++i) {
    for (const auto& [open, close] :
         {std::pair{"<!--", "-->"}, std::pair{"<![CDATA[", "]]>"}, std::pair{"<?", "?>"}}) {
      if (text.compare(i, std::strlen(open), open) == 0) {
        i = std::min(text.find(close, i + std::strlen(open)), text.size());
        break;
      }
    }
    if (text.compare(i, 2, "&#") != 0) continue;
    const int base = text.compare(i + 2, 1, "x") == 0 ? 16 : 10;
    std::size_t end = i + (base == 16 ? 3 : 2);
    unsigned long code = 0;
    for (; end < text.size() && IsDigit(text[end], base); ++end) {
      // Saturates past the largest code point, so that no number of digits overflows.
      code = std::min(code * base + DigitValue(text[end]), 0x110000ul);
    }
    if (end < text.size() && text[end] == ';' && !IsXmlChar(code)) {
      throw Error(source.At(static_cast<std::ptrdiff_t>(i)),
                  "malformed XML: character reference '" + text.substr(i, end + 1 - i) +
                      "' is to " + CodePoint(code) + ", which XML does not allow");
    }
  }
}

XmlElement Convert(const pugi::xml_node& node, const XmlSource& source, int depth) {
  // offset_debug() points at the element's name; its '<' is the byte before.
  XmlElement element{node.name(), {}, {}, source.At(node.offset_debug() - 1)};
  if (depth > kMaxDepth) {
    throw Error(element.origin, "<" + element.name + "> is nested " + std::to_string(depth) +
                                    " elements deep; the loader reads at most " +
                                    std::to_string(kMaxDepth) + " levels");
  }
  for (const pugi::xml_attribute& attribute : node.attributes()) {
    if (element.Find(attribute.name())) {
      throw Error(element.origin, "attribute '" + std::string(attribute.name()) + "' of <" +
                                      element.name + "> is given twice");
    }
    element.attributes.push_back({attribute.name(), attribute.value()});
  }
  for (const pugi::xml_node& child : node.children()) {
    switch (child.type()) {
      case pugi::node_element:
        element.children.push_back(Convert(child, source, depth + 1));
        break;
      case pugi::node_pcdata:
      case pugi::node_cdata:
        if (!IsBlank(child.value())) {
          throw Error(source.At(child.offset_debug()), "unexpected text in <" + element.name +
                                                           ">: values are written as attributes");
        }
        break;
      default:  // comments, declarations and processing instructions carry no content
        break;
    }
  }
  return element;
}

}  // namespace

const std::string* XmlElement::Find(std::string_view attribute) const {
  for (const XmlAttribute& a : attributes) {
    if (a.name == attribute) return &a.value;
  }
  return nullptr;
}

XmlElement ParseXml(const XmlSource& source) {
  CheckCharacters(source);
  pugi::xml_document document;
  const std::string& text = source.text();
  const pugi::xml_parse_result result =
      document.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw Error(source.At(result.offset), std::string("malformed XML: ") + result.description());
  }
  // A successful parse has a root element: pugixml reports a document without one as an error.
  return Convert(document.document_element(), source, 1);
}

}  // namespace blocksim
