#include "blocks/adrc/adrc_law.h"

#include "blocks/adrc/adrc_order.h"

namespace blocksim {
namespace {

const ParameterTable<AdrcLawSettings>& Table() {
  using S = AdrcLawSettings;
  static const ParameterTable<S> table(
      "AdrcLaw",
      {Field("order", &S::order, "", "n: the estimate xhat has n + 1 elements").Rule(AdrcOrder()),
       Field("b0", &S::b0, "", "the observer's input gain").Rule(NonZero()).Required(),
       Field("form", &S::form, "",
             "\"printed\": u0 - xhat_{n+1}/b0 (eq. 37); \"standard\": (u0 - xhat_{n+1})/b0")
           .Rule(OneOf({"printed", "standard"}))});
  return table;
}

}  // namespace

AdrcLaw::AdrcLaw(const AdrcLawSettings& settings)
    : Block(Table().block_type()),
      settings_(Table().Check(settings)),
      standard_(settings_.form == "standard"),
      feedback_(DeclareInput("u0")),
      estimate_(DeclareInput("xhat", settings_.order + 1)) {
  DeclareOutput("u", 1, "", Feedthrough::All());
}

void AdrcLaw::CalcOutput(int, const Context& context, VectorRef output) const {
  const double u0 = context.input_value(feedback_);
  const double disturbance = context.input(estimate_)[settings_.order];
  const double b0 = settings_.b0;
  output[0] = standard_ ? (u0 - disturbance) / b0 : u0 - disturbance / b0;
}

BlockType AdrcLaw::Describe() {
  return DescribeBlock<AdrcLaw>(Table(), BlockCategory::kAdrc,
                                "ADRC control law: cancels the estimated generalized disturbance",
                                "printed (eq. 37): u = u0 - xhat_{n+1} / b0\n"
                                "standard: u = (u0 - xhat_{n+1}) / b0",
                                {{"b0", 1.75512}});
}

}  // namespace blocksim
