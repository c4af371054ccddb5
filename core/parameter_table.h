#pragma once
// One declaration per block parameter. A block keeps its parameters in a plain settings struct,
// whose member initialisers are the defaults, and lists them once in a ParameterTable: name,
// member, unit, help, rule, whether it is required and whether a run may change it. Reading
// parameters into the struct, checking a struct built in C++, the registry's description and
// docs/blocks.md all come from that table.
//
//   struct GainSettings { double k = 1; int width = 1; };
//   const ParameterTable<GainSettings>& Table() {
//     static const ParameterTable<GainSettings> table("Gain", {
//         Field("k", &GainSettings::k, "", "the gain"),
//         Field("width", &GainSettings::width, "", "the width of u and y").Rule(AtLeast(1))});
//     return table;
//   }
//
// A field's kind follows its member's type: double (number), int (integer), std::vector<double>
// (vector), std::string (text), std::uint64_t (seed). Numbers and vectors are finite and integers
// non-negative unless the field says otherwise; integers are structural (a change needs a new
// compile: widths, orders), everything else is tunable.

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/parameter_rule.h"
#include "core/parameters.h"

namespace blocksim {

// "parameter '<name>' of <type> <statement>, got <value>".
[[noreturn]] void FailParameterRule(const std::string& block_type, const std::string& name,
                                    const std::string& statement, const ParameterValue& value);

template <class Settings>
class ParameterField {
 public:
  template <class T, class Base>
  ParameterField(std::string name, T Base::*member, std::string unit, std::string help) {
    const auto settings_member = static_cast<T Settings::*>(member);
    spec_.name = std::move(name);
    spec_.unit = std::move(unit);
    spec_.help = std::move(help);
    spec_.kind = KindOf<T>();
    spec_.tunable = !std::is_same_v<T, int>;
    if constexpr (std::is_same_v<T, int>) rule_ = AtLeast(0);
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::vector<double>>) {
      rule_ = Finite();
    }
    // The member's type is known only here: each operation is bound to it once.
    value_ = [settings_member](const Settings& s) { return ToValue(s.*settings_member); };
    read_ = [settings_member](const Parameters& p, const std::string& name, Settings& s) {
      Assign(p, name, s.*settings_member);
    };
    check_ = [settings_member](const ParameterField& field, const std::string& type,
                               const Settings& s) { field.CheckValue(type, s.*settings_member); };
  }

  ParameterField&& Rule(ParameterRule rule) && {
    rule_ = std::move(rule);
    return std::move(*this);
  }
  // No neutral default exists: the user must give it (the struct's value is only a placeholder).
  ParameterField&& Required() && {
    required_ = true;
    return std::move(*this);
  }
  ParameterField&& Structural() && {
    spec_.tunable = false;
    return std::move(*this);
  }
  // A text that names a file (ParameterSpec::path).
  ParameterField&& Path() && {
    spec_.path = true;
    return std::move(*this);
  }

  const std::string& name() const { return spec_.name; }

  ParameterSpec Spec() const {
    ParameterSpec spec = spec_;
    spec.rule = rule_.statement;
    if (!required_) spec.default_value = value_(Settings{});
    return spec;
  }

  void Read(const Parameters& parameters, Settings& settings) const {
    read_(parameters, spec_.name, settings);
  }
  void Check(const std::string& block_type, const Settings& settings) const {
    check_(*this, block_type, settings);
  }
  ParameterValue Value(const Settings& settings) const { return value_(settings); }

 private:
  template <class T>
  static ParameterKind KindOf() {
    if constexpr (std::is_same_v<T, double>) return ParameterKind::kNumber;
    if constexpr (std::is_same_v<T, int>) return ParameterKind::kInteger;
    if constexpr (std::is_same_v<T, std::vector<double>>) return ParameterKind::kVector;
    if constexpr (std::is_same_v<T, std::string>) return ParameterKind::kText;
    if constexpr (std::is_same_v<T, std::uint64_t>) return ParameterKind::kSeed;
  }

  static ParameterValue ToValue(double v) { return v; }
  static ParameterValue ToValue(int v) { return static_cast<double>(v); }
  static ParameterValue ToValue(const std::vector<double>& v) { return v; }
  static ParameterValue ToValue(const std::string& v) { return v; }
  static ParameterValue ToValue(std::uint64_t v) { return v; }

  static void Assign(const Parameters& p, const std::string& name, double& out) {
    out = p.GetNumber(name);
  }
  static void Assign(const Parameters& p, const std::string& name, int& out) {
    out = p.GetInteger(name);
  }
  static void Assign(const Parameters& p, const std::string& name, std::vector<double>& out) {
    out = p.GetVector(name);
  }
  static void Assign(const Parameters& p, const std::string& name, std::string& out) {
    out = p.GetText(name);
  }
  static void Assign(const Parameters& p, const std::string& name, std::uint64_t& out) {
    out = p.GetSeed(name);
  }

  void Fail(const std::string& block_type, const std::string& statement,
            const ParameterValue& value) const {
    FailParameterRule(block_type, spec_.name, statement, value);
  }
  void CheckValue(const std::string& block_type, double value) const {
    if (required_ && std::isnan(value)) Fail(block_type, "is required (" + spec_.help + ")", value);
    if (!rule_.Holds(value)) Fail(block_type, rule_.statement, value);
  }
  void CheckValue(const std::string& block_type, int value) const {
    if (!rule_.Holds(static_cast<double>(value))) Fail(block_type, rule_.statement, ToValue(value));
  }
  void CheckValue(const std::string& block_type, const std::vector<double>& value) const {
    if (required_ && value.empty()) Fail(block_type, "is required (" + spec_.help + ")", value);
    for (double element : value) {
      if (!rule_.Holds(element)) Fail(block_type, rule_.statement + " in every element", value);
    }
  }
  void CheckValue(const std::string& block_type, const std::string& value) const {
    if (!rule_.Holds(value)) Fail(block_type, rule_.statement, value);
  }
  void CheckValue(const std::string&, std::uint64_t) const {}

  ParameterSpec spec_;
  ParameterRule rule_;
  bool required_ = false;
  std::function<ParameterValue(const Settings&)> value_;
  std::function<void(const Parameters&, const std::string&, Settings&)> read_;
  std::function<void(const ParameterField&, const std::string&, const Settings&)> check_;
};

// Deduces the settings type from the member: Field("k", &GainSettings::k, "", "the gain").
// A member of a base struct (EsoSettings::w0 in NlesoSettings) needs the settings type named:
// Field<NlesoSettings>("w0", &EsoSettings::w0, ...).
template <class Settings, class T, class Base>
ParameterField<Settings> Field(std::string name, T Base::*member, std::string unit,
                               std::string help) {
  return ParameterField<Settings>(std::move(name), member, std::move(unit), std::move(help));
}
template <class T, class Settings>
ParameterField<Settings> Field(std::string name, T Settings::*member, std::string unit,
                               std::string help) {
  return ParameterField<Settings>(std::move(name), member, std::move(unit), std::move(help));
}

template <class Settings>
class ParameterTable {
 public:
  ParameterTable(std::string block_type, std::vector<ParameterField<Settings>> fields)
      : block_type_(std::move(block_type)), fields_(std::move(fields)) {}

  const std::string& block_type() const { return block_type_; }

  std::vector<ParameterSpec> Specs() const {
    std::vector<ParameterSpec> specs;
    for (const auto& field : fields_) specs.push_back(field.Spec());
    return specs;
  }

  // Settings from parameters that the registry has completed (every field present, of its
  // kind), checked.
  Settings Read(const Parameters& complete) const {
    Settings settings{};
    for (const auto& field : fields_) field.Read(complete, settings);
    return Check(settings);
  }

  // `settings` unchanged when every field obeys its rule; throws ParameterError otherwise.
  const Settings& Check(const Settings& settings) const {
    for (const auto& field : fields_) field.Check(block_type_, settings);
    return settings;
  }

  // The parameters `settings` stands for, as the registry would complete them.
  Parameters Values(const Settings& settings) const {
    Parameters values;
    for (const auto& field : fields_) values.Set(field.name(), field.Value(settings));
    return values;
  }

 private:
  std::string block_type_;
  std::vector<ParameterField<Settings>> fields_;
};

}  // namespace blocksim
