#pragma once
// A parsed XML file as a plain tree of elements and attributes, each element with the origin of
// its '<'. The format keeps every value in attributes, so text content is rejected here and the
// rest of the loader never sees the XML library.

#include <string>
#include <string_view>
#include <vector>

#include "core/base/errors.h"
#include "core/loader/xml_source.h"

namespace blocksim {

struct XmlAttribute {
  std::string name;
  std::string value;
};

struct XmlElement {
  std::string name;
  std::vector<XmlAttribute> attributes;  // in document order
  std::vector<XmlElement> children;
  Origin origin;

  // nullptr when the attribute is absent (an empty value is present).
  const std::string* Find(std::string_view attribute) const;
};

// Throws Error at the line and column of malformed XML, of a repeated attribute, and of text
// inside an element.
XmlElement ParseXml(const XmlSource& source);

}  // namespace blocksim
