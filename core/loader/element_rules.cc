#include "core/loader/element_rules.h"

#include <cmath>
#include <sstream>

#include "core/base/join_names.h"
#include "core/base/numbers.h"
#include "core/loader/seed.h"

namespace blocksim {
namespace {

std::string JoinRules(std::initializer_list<ChildRule> rules) {
  return JoinNames(rules, [](const ChildRule& rule) { return "<" + std::string(rule.name) + ">"; });
}

}  // namespace

std::string DescribeAttribute(const XmlElement& element, std::string_view attribute) {
  return DescribeAttribute(element.name, attribute);
}

std::string DescribeAttribute(std::string_view element, std::string_view attribute) {
  return "attribute '" + std::string(attribute) + "' of <" + std::string(element) + ">";
}

void CheckAttributes(const XmlElement& element, std::initializer_list<std::string_view> allowed) {
  for (const XmlAttribute& attribute : element.attributes) {
    bool known = false;
    for (std::string_view name : allowed) known = known || attribute.name == name;
    if (!known) {
      throw Error(element.origin, "<" + element.name + "> has no attribute '" + attribute.name +
                                      "' (its attributes: " + JoinNames(allowed) + ")");
    }
  }
}

const std::string& RequiredAttribute(const XmlElement& element, std::string_view name) {
  const std::string* value = element.Find(name);
  if (!value) {
    throw Error(element.origin,
                "<" + element.name + "> needs attribute '" + std::string(name) + "'");
  }
  return *value;
}

void CheckChildren(const XmlElement& element, std::initializer_list<ChildRule> rules,
                   bool ordered) {
  int last = -1;  // index in `rules` of the previous child
  for (const XmlElement& child : element.children) {
    int index = 0;
    for (const ChildRule& rule : rules) {
      if (rule.name == child.name) break;
      ++index;
    }
    if (index == static_cast<int>(rules.size())) {
      throw Error(child.origin, "<" + element.name + "> has no element <" + child.name +
                                    "> (its elements: " + JoinRules(rules) + ")");
    }
    if (!ordered) continue;
    const ChildRule& rule = *(rules.begin() + index);
    if (index == last && !rule.repeated) {
      throw Error(child.origin, "<" + child.name + "> appears twice in <" + element.name + ">");
    }
    if (index < last) {
      throw Error(child.origin, "<" + child.name + "> is out of order: the elements of <" +
                                    element.name + "> come in the order " + JoinRules(rules));
    }
    last = index;
  }
}

double PlainNumber(const XmlElement& element, std::string_view attribute, const std::string& text) {
  const std::optional<double> value = ParseNumber(text);
  if (!value || !std::isfinite(*value)) {
    throw Error(element.origin,
                DescribeAttribute(element, attribute) + " must be a number, got '" + text + "'");
  }
  return *value;
}

int PlainInteger(const XmlElement& element, std::string_view attribute, const std::string& text,
                 int minimum) {
  const std::optional<double> value = ParseNumber(text);
  if (!value || std::floor(*value) != *value || *value < minimum || *value >= 2147483648.0) {
    throw Error(element.origin, DescribeAttribute(element, attribute) +
                                    " must be a whole number of at least " +
                                    std::to_string(minimum) + ", got '" + text + "'");
  }
  return static_cast<int>(*value);
}

std::uint64_t PlainSeed(const XmlElement& element, std::string_view attribute,
                        const std::string& text) {
  const std::optional<std::uint64_t> seed = ParseSeed(text);
  if (!seed) {
    throw Error(element.origin, DescribeAttribute(element, attribute) +
                                    " must be a whole number from 0 to 2^64-1, got '" + text + "'");
  }
  return *seed;
}

std::pair<double, double> PlainRange(const XmlElement& element, std::string_view attribute,
                                     const std::string& text) {
  std::istringstream words(text);
  std::string lo;
  std::string hi;
  std::string extra;
  words >> lo >> hi >> extra;
  const std::optional<double> a = ParseNumber(lo);
  const std::optional<double> b = ParseNumber(hi);
  if (!a || !b || !extra.empty() || !std::isfinite(*a) || !std::isfinite(*b) || !(*a < *b)) {
    throw Error(element.origin, DescribeAttribute(element, attribute) +
                                    " must be two numbers 'low high' with low < high, got '" +
                                    text + "'");
  }
  return {*a, *b};
}

}  // namespace blocksim
