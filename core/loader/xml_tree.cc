#include "core/loader/xml_tree.h"

#include <pugixml.hpp>

namespace blocksim {
namespace {

bool IsBlank(std::string_view text) {
  return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

XmlElement Convert(const pugi::xml_node& node, const XmlSource& source) {
  // offset_debug() points at the element's name; its '<' is the byte before.
  XmlElement element{node.name(), {}, {}, source.At(node.offset_debug() - 1)};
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
        element.children.push_back(Convert(child, source));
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
  pugi::xml_document document;
  const std::string& text = source.text();
  const pugi::xml_parse_result result =
      document.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw Error(source.At(result.offset), std::string("malformed XML: ") + result.description());
  }
  // A successful parse has a root element: pugixml reports a document without one as an error.
  return Convert(document.document_element(), source);
}

}  // namespace blocksim
