#include "blocks/adrc/nlsef.h"

#include "blocks/adrc/fal.h"

namespace blocksim {
namespace {

const ParameterTable<NlsefSettings>& Table() {
  using S = NlsefSettings;
  static const ParameterTable<S> table(
      "Nlsef", {Field("beta1", &S::beta1, "", "gain of e1").Rule(NonNegative()).Required(),
                Field("beta2", &S::beta2, "", "gain of e2").Rule(NonNegative()).Required(),
                Field("alpha1", &S::alpha1, "", "fal exponent of e1 (customarily below 1)")
                    .Rule(Positive())
                    .Required(),
                Field("alpha2", &S::alpha2, "", "fal exponent of e2 (customarily above 1)")
                    .Rule(Positive())
                    .Required(),
                Field("delta", &S::delta, "", "width of fal's linear part; 0: none")
                    .Rule(NonNegative())
                    .Required()});
  return table;
}

}  // namespace

Nlsef::Nlsef(const NlsefSettings& settings)
    : StateErrorFeedback(Table().block_type()), s_(Table().Check(settings)) {}

double Nlsef::Law(double e1, double e2) const {
  return s_.beta1 * Fal(e1, s_.alpha1, s_.delta) + s_.beta2 * Fal(e2, s_.alpha2, s_.delta);
}

BlockType Nlsef::Describe() {
  // Gains near the paper's INLSEF gains at zero error, with Han's customary exponents.
  return DescribeBlock<Nlsef>(
      Table(), BlockCategory::kAdrc, "Han's nonlinear state error feedback with fal",
      "u0 = beta1 fal(e1, alpha1, delta) + beta2 fal(e2, alpha2, delta)\n"
      "e1 = z1 - xhat1,  e2 = z2 - xhat2,  fal from eq. (6)",
      {{"beta1", 2.5}, {"beta2", 2.0}, {"alpha1", 0.75}, {"alpha2", 1.5}, {"delta", 0.01}});
}

}  // namespace blocksim
