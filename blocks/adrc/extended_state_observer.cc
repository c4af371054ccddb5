#include "blocks/adrc/extended_state_observer.h"

#include "blocks/parameter_rules.h"

namespace blocksim {

double Binomial(int n, int k) {
  double c = 1;
  for (int j = 1; j <= k; ++j) c = c * (n - k + j) / j;
  return c;
}

ExtendedStateObserver::ExtendedStateObserver(const ParameterRules& rules, const EsoSettings& s,
                                             GainRule rule)
    : Block(rules.block_type()),
      order_(rules.AtLeast("order", s.order, 1)),
      b0_(rules.Finite("b0", s.b0)),
      beta_(order_ + 1) {
  const std::string states = "order + 1 = " + std::to_string(order_ + 1) + " states";
  if (s.beta.empty()) {
    rules.Positive("w0", s.w0);
    for (int i = 1; i <= order_ + 1; ++i) beta_[i - 1] = rule(order_, i, s.w0);
  } else {
    rules.Size("beta", s.beta.size(), order_ + 1, states);
    for (int i = 0; i <= order_; ++i) beta_[i] = rules.Positive("beta", s.beta[i]);
  }
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(order_ + 1);
  if (!s.x0.empty()) {
    rules.Size("x0", s.x0.size(), order_ + 1, states);
    for (int i = 0; i <= order_; ++i) x0[i] = rules.Finite("x0", s.x0[i]);
  }
  std::vector<std::string> names;
  for (int i = 1; i <= order_ + 1; ++i) names.push_back("xhat" + std::to_string(i));
  DeclareInput("y");
  DeclareInput("u");
  DeclareOutput("xhat", order_ + 1, "", Feedthrough::None());
  DeclareContinuousState(std::move(x0), std::move(names));
}

void ExtendedStateObserver::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.continuous_state();
}

void ExtendedStateObserver::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const auto xhat = context.continuous_state();
  Injection(context.input_value(kMeasurement) - xhat[0], derivatives);
  derivatives.head(order_) += xhat.tail(order_);
  derivatives[order_ - 1] += b0_ * context.input_value(kControl);
}

std::vector<ParameterSpec> ExtendedStateObserver::CommonSpecs(const std::string& beta_rule) {
  const EsoSettings d;
  return {
      Integer("order", d.order, "n, the plant's relative degree; the observer has n + 1 states"),
      Number("w0", d.w0, "rad/s", "observer bandwidth, used when beta is empty"),
      Vector("beta", d.beta, "", "gains beta_1..beta_n+1; empty: " + beta_rule),
      Number("b0", d.b0, "", "input gain of u in the n-th equation"),
      Vector("x0", d.x0, "", "initial estimate xhat(0), n + 1 values; empty: zeros")};
}

EsoSettings ExtendedStateObserver::CommonSettings(const Parameters& p) {
  return {p.GetInteger("order"), p.GetNumber("w0"), p.GetVector("beta"), p.GetNumber("b0"),
          p.GetVector("x0")};
}

}  // namespace blocksim
