#include "blocks/adrc/adrc_law.h"

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("AdrcLaw");

AdrcLawSettings FromParameters(const Parameters& p) {
  return {p.GetInteger("order"), p.GetNumber("b0"), p.GetText("form")};
}

bool IsStandard(const std::string& form) {
  if (form != "printed" && form != "standard") {
    kRules.Fail("form", "must be \"printed\" or \"standard\", got \"" + form + "\"");
  }
  return form == "standard";
}

}  // namespace

AdrcLaw::AdrcLaw(const AdrcLawSettings& s)
    : Block("AdrcLaw"),
      order_(kRules.AtLeast("order", s.order, 1)),
      b0_(kRules.NonZero("b0", s.b0)),
      standard_(IsStandard(s.form)) {
  DeclareInput("u0");
  DeclareInput("xhat", order_ + 1);
  DeclareOutput("u", 1, "", Feedthrough::All());
}

AdrcLaw::AdrcLaw(const Parameters& parameters)
    : AdrcLaw(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

void AdrcLaw::CalcOutput(int, const Context& context, VectorRef output) const {
  const double u0 = context.input_value(kFeedback);
  const double disturbance = context.input(kEstimate)[order_];
  output[0] = standard_ ? (u0 - disturbance) / b0_ : u0 - disturbance / b0_;
}

BlockType AdrcLaw::Describe() {
  const AdrcLawSettings d;
  return {"AdrcLaw",
          "adrc",
          "ADRC control law: cancels the estimated generalized disturbance",
          "printed (eq. 37): u = u0 - xhat_{n+1} / b0\n"
          "standard: u = (u0 - xhat_{n+1}) / b0",
          {Integer("order", d.order, "n: the estimate xhat has n + 1 elements"),
           Number("b0", d.b0, "", "the observer's input gain"),
           Text("form", d.form,
                "\"printed\": u0 - xhat_{n+1}/b0 (eq. 37); \"standard\": "
                "(u0 - xhat_{n+1})/b0")},
          [](const Parameters& p) { return std::make_unique<AdrcLaw>(p); }};
}

}  // namespace blocksim
