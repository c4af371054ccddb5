#include "core/loader/expression.h"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>

#include "core/base/join_names.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool IsControl(char c) {
  const unsigned char code = static_cast<unsigned char>(c);
  return (code < 0x20 && !IsBlank(c)) || code == 0x7F;
}
bool EndsOperand(char c) { return IsNameChar(c) || c == ')' || c == '.'; }
bool StartsOperand(char c) { return IsNameChar(c) || c == '(' || c == '.'; }

std::string_view Trim(std::string_view text) {
  while (!text.empty() && IsBlank(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsBlank(text.back())) text.remove_suffix(1);
  return text;
}

bool HasTopLevelComma(std::string_view text) {
  int depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) return true;
  }
  return false;
}

// Whether the blanks at text[begin, end) separate two elements: an operand ends before them
// and one starts after them, possibly behind a sign that sticks to it ("1 -2").
bool SeparatesElements(std::string_view text, size_t begin, size_t end) {
  if (begin == 0 || end == text.size() || !EndsOperand(text[begin - 1])) return false;
  const char next = text[end];
  if (StartsOperand(next)) return true;
  return (next == '+' || next == '-') && end + 1 < text.size() && StartsOperand(text[end + 1]);
}

std::string Quote(std::string_view text) { return "'" + std::string(text) + "'"; }

// The constants of the expression language beyond muParser's own. muParser's _pi and _e are
// written to 13 digits (3.141592653589), so they are replaced by the exact doubles; inf makes a
// one-sided limit writable (lower="-inf").
const std::pair<const char*, double> kConstants[] = {
    {"_pi", std::numbers::pi},
    {"pi", std::numbers::pi},
    {"_e", std::numbers::e},
    {"inf", std::numeric_limits<double>::infinity()},
};

void DefineConstants(mu::Parser& parser) {
  for (const auto& [name, value] : kConstants) parser.DefineConst(name, value);
}

// The names and the number literals of an expression, in order.
std::vector<std::string_view> Tokens(std::string_view text) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < text.size()) {
    if (!IsNameChar(text[i]) && text[i] != '.') {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < text.size() && (IsNameChar(text[end]) || text[end] == '.')) ++end;
    // An exponent's sign belongs to the literal: 1e-400.
    if (std::isdigit(static_cast<unsigned char>(text[i])) && end < text.size() &&
        (text[end] == '-' || text[end] == '+') && (text[end - 1] == 'e' || text[end - 1] == 'E')) {
      for (++end; end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]));) ++end;
    }
    tokens.push_back(text.substr(i, end - i));
    i = end;
  }
  return tokens;
}

// A number literal beyond the range of a double (1e400), if the expression has one.
std::optional<std::string_view> OverflowingLiteral(std::string_view text) {
  for (std::string_view token : Tokens(text)) {
    if (!std::isdigit(static_cast<unsigned char>(token[0])) && token[0] != '.') continue;
    // Read wider than a double: a literal past its range is then a large finite value.
    long double value = 0;
    const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
    if (result.ec == std::errc{} && value > std::numeric_limits<double>::max()) return token;
  }
  return std::nullopt;
}

bool NamesInfinity(std::string_view text) {
  const std::vector<std::string_view> tokens = Tokens(text);
  return std::find(tokens.begin(), tokens.end(), "inf") != tokens.end();
}

}  // namespace

void Scope::Define(const std::string& name, double value) { values_.emplace_back(name, value); }

std::string Scope::Names() const {
  return JoinNames(values_, [](const auto& entry) { return entry.first; });
}

std::optional<std::string> CheckParameterName(const std::string& name) {
  const bool identifier = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                          std::all_of(name.begin(), name.end(), IsNameChar);
  if (!identifier) {
    return "parameter name " + Quote(name) +
           " must be letters, digits and '_', not starting with a digit";
  }
  mu::Parser parser;
  DefineConstants(parser);
  if (parser.GetFunDef().count(name) || parser.GetConst().count(name)) {
    return "parameter name " + Quote(name) +
           " is taken by a function or constant of the expression language";
  }
  return std::nullopt;
}

std::vector<std::string> SplitList(std::string_view text) {
  text = Trim(text);
  std::vector<std::string> elements;
  const bool on_commas = HasTopLevelComma(text);
  int depth = 0;
  size_t start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth != 0) continue;
    if (on_commas && c == ',') {
      elements.emplace_back(Trim(text.substr(start, i - start)));
      start = i + 1;
    } else if (!on_commas && IsBlank(c)) {
      size_t end = i;
      while (end < text.size() && IsBlank(text[end])) ++end;
      if (SeparatesElements(text, i, end)) {
        elements.emplace_back(text.substr(start, i - start));
        start = end;
      }
      i = end - 1;
    }
  }
  elements.emplace_back(Trim(text.substr(start)));
  return elements;
}

double EvaluateNumber(const std::string& text, const Scope& scope, const Origin& origin,
                      const std::string& what) {
  if (Trim(text).empty()) throw Error(origin, what + " is empty");
  // muParser skips some control characters ("a\x01" is a) and stops at others, and a message
  // that quotes the text would carry them to the terminal.
  if (const auto control = std::find_if(text.begin(), text.end(), IsControl);
      control != text.end()) {
    char code[8];
    std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned char>(*control));
    throw Error(origin, what + ": control character " + code + " at position " +
                            std::to_string(control - text.begin()) + " of the expression");
  }
  if (const std::vector<std::string> elements = SplitList(text); elements.size() != 1) {
    throw Error(origin, what + " must be one number, got " + std::to_string(elements.size()) +
                            " values in " + Quote(text));
  }
  // A plain number needs no parser; this also keeps numbers such as "1e-4" exact.
  if (const std::optional<double> number = ParseNumber(text); number && std::isfinite(*number)) {
    return *number;
  }
  if (const std::optional<std::string_view> literal = OverflowingLiteral(text)) {
    throw Error(origin, what + ": the number " + Quote(*literal) +
                            " overflows: doubles end at 1.8e308 (write inf for an infinite value)");
  }
  double value = 0;
  try {
    mu::Parser parser;
    DefineConstants(parser);
    for (const auto& [name, number] : scope.values()) parser.DefineConst(name, number);
    parser.SetExpr(text);
    value = parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    const std::string& token = e.GetToken();
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && !token.empty() && IsNameChar(token[0]) &&
        !std::isdigit(static_cast<unsigned char>(token[0]))) {
      throw Error(origin, what + ": undefined name " + Quote(token) + " in " + Quote(text) +
                              " (names defined here: " + scope.Names() + ")");
    }
    std::string message = e.GetMsg();
    if (message.find("position") == std::string::npos && e.GetPos() >= 0) {
      message += " at position " + std::to_string(e.GetPos());
    }
    throw Error(origin, what + ": cannot evaluate " + Quote(text) + ": " + message);
  }
  // An infinity the expression asks for (lower="-inf") is the parameter's rules' business.
  if (std::isinf(value) && NamesInfinity(text)) return value;
  if (!std::isfinite(value)) {
    throw Error(origin, what + ": " + Quote(text) + " is not finite (" + FormatNumber(value) + ")");
  }
  return value;
}

std::vector<double> EvaluateVector(const std::string& text, const Scope& scope,
                                   const Origin& origin, const std::string& what) {
  if (Trim(text).empty()) throw Error(origin, what + " is empty");
  const std::vector<std::string> elements = SplitList(text);
  std::vector<double> values;
  for (size_t i = 0; i < elements.size(); ++i) {
    const std::string place = elements.size() == 1 ? what
                                                   : what + ", element " + std::to_string(i + 1) +
                                                         " of " + std::to_string(elements.size());
    values.push_back(EvaluateNumber(elements[i], scope, origin, place));
  }
  return values;
}

}  // namespace blocksim
