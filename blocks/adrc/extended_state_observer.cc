#include "blocks/adrc/extended_state_observer.h"

#include "blocks/parameter_checks.h"

namespace blocksim {

double Binomial(int n, int k) {
  double c = 1;
  for (int j = 1; j <= k; ++j) c = c * (n - k + j) / j;
  return c;
}

ExtendedStateObserver::ExtendedStateObserver(const std::string& type, const EsoSettings& s,
                                             GainRule rule)
    : Block(type), order_(s.order), b0_(s.b0), beta_(order_ + 1) {
  const std::string states = "order + 1 = " + std::to_string(order_ + 1) + " states";
  if (s.beta.empty()) {
    if (!(s.w0 > 0)) FailParameter(type, "w0", "must be positive when beta is empty, got 0");
    for (int i = 1; i <= order_ + 1; ++i) beta_[i - 1] = rule(order_, i, s.w0);
  } else {
    CheckSize(type, "beta", s.beta.size(), order_ + 1, states);
    beta_ = ToEigen(s.beta);
  }
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(order_ + 1);
  if (!s.x0.empty()) {
    CheckSize(type, "x0", s.x0.size(), order_ + 1, states);
    x0 = ToEigen(s.x0);
  }
  std::vector<std::string> names;
  for (int i = 1; i <= order_ + 1; ++i) names.push_back("xhat" + std::to_string(i));
  measurement_ = DeclareInput("y");
  control_ = DeclareInput("u");
  DeclareOutput("xhat", order_ + 1, "", Feedthrough::None());
  DeclareContinuousState(std::move(x0), std::move(names));
}

void ExtendedStateObserver::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.continuous_state();
}

void ExtendedStateObserver::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const auto xhat = context.continuous_state();
  Injection(context.input_value(measurement_) - xhat[0], derivatives);
  for (int i = 0; i < order_; ++i) derivatives[i] += xhat[i + 1];
  derivatives[order_ - 1] += b0_ * context.input_value(control_);
}

}  // namespace blocksim
