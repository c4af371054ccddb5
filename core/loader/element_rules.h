#pragma once
// The checks every element of the format goes through: which attributes and children it may
// have, which are required, and plain (non-expression) values. Each throws Error at the
// element's origin, naming the element and the attribute.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include "core/loader/xml_tree.h"

namespace blocksim {

// Throws for an attribute not in `allowed`, listing the allowed ones.
void CheckAttributes(const XmlElement& element, std::initializer_list<std::string_view> allowed);

// The attribute's value; throws when it is absent.
const std::string& RequiredAttribute(const XmlElement& element, std::string_view name);

// One kind of child element, and whether it may appear more than once.
struct ChildRule {
  std::string_view name;
  bool repeated = false;
};

// Throws for a child not among `rules`, for a child out of the order `rules` lists, and for a
// second child of a kind that may appear once. With `ordered` false, children may come in any
// order (and every kind may repeat).
void CheckChildren(const XmlElement& element, std::initializer_list<ChildRule> rules,
                   bool ordered = true);

// Plain values: strict, locale-independent numbers, never expressions.
double PlainNumber(const XmlElement& element, std::string_view attribute, const std::string& text);
// A whole number in [minimum, 2^31).
int PlainInteger(const XmlElement& element, std::string_view attribute, const std::string& text,
                 int minimum);
// A seed: a whole number in [0, 2^64), read exactly.
std::uint64_t PlainSeed(const XmlElement& element, std::string_view attribute,
                        const std::string& text);
// Two numbers "lo hi" with lo < hi, as for axis limits.
std::pair<double, double> PlainRange(const XmlElement& element, std::string_view attribute,
                                     const std::string& text);

// "attribute 'width' of <figure>", for messages.
std::string DescribeAttribute(const XmlElement& element, std::string_view attribute);
std::string DescribeAttribute(std::string_view element, std::string_view attribute);

}  // namespace blocksim
