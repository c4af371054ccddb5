#pragma once
// The shape every extended state observer (ESO) of order n shares (the paper's eqs. (4), (5),
// (10)): n + 1 states estimate y, its n - 1 derivatives and the generalized disturbance
// x_{n+1} = L(t), driven by the output error e = y - xhat1,
//
//   xhat_i'     = xhat_{i+1} + h_i(e)              i = 1 .. n - 1
//   xhat_n'     = xhat_{n+1} + b0 u + h_n(e)
//   xhat_{n+1}' = h_{n+1}(e)
//
// The injections h_i distinguish the observers: beta_i e (Leso), beta_i g_i(w0 e) (Nleso),
// beta_i fal(e, alpha_i, delta) (HanEso). The gains beta_i are given explicitly or follow from
// the bandwidth w0 by a rule of each observer.
//
// Ports: inputs y (measured output) and u (the control the plant receives); output xhat
// (width n + 1) from the state only, so an observer in a feedback loop forms no algebraic loop.
// Units are the plant's: in the paper y is in rad/s and u in V.
//
// The paper's observers (order 2, w0 = 35, b0 = Kt / (L J N)) are set in models/, not here: a
// library observer has no plant to default to.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "blocks/adrc/adrc_order.h"
#include "core/block.h"
#include "core/parameter_table.h"

namespace blocksim {

struct EsoSettings {
  int order = 2;                  // n, the plant's relative degree; the observer has n + 1 states
  double w0 = 0;                  // bandwidth [rad/s], the source of the gains when beta is empty
  std::vector<double> beta = {};  // gains beta_1 .. beta_{n+1}; empty: from w0
  // The input gain of u in the n-th equation. Plant-specific, so it has no default.
  double b0 = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x0 = {};  // xhat(0); empty: zeros
};

// The fields every ESO's parameter table starts with; `beta_rule` documents the gain rule.
template <class Settings>
std::vector<ParameterField<Settings>> EsoFields(const std::string& beta_rule) {
  return {
      Field<Settings>("order", &EsoSettings::order, "",
                      "n, the plant's relative degree; the observer has n + 1 states")
          .Rule(AdrcOrder()),
      Field<Settings>("w0", &EsoSettings::w0, "rad/s",
                      "observer bandwidth, used when beta is empty")
          .Rule(NonNegative()),
      Field<Settings>("beta", &EsoSettings::beta, "", "gains beta_1..beta_n+1; empty: " + beta_rule)
          .Rule(Positive()),
      Field<Settings>("b0", &EsoSettings::b0, "", "input gain of u in the n-th equation")
          .Required(),
      Field<Settings>("x0", &EsoSettings::x0, "",
                      "initial estimate xhat(0), n + 1 values; empty: zeros")};
}

class ExtendedStateObserver : public Block {
 public:
  int order() const { return order_; }
  double b0() const { return b0_; }
  const Eigen::VectorXd& beta() const { return beta_; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

  // Writes h_i(e), i = 1 .. n + 1, into `injection`. Public for the sampled observers
  // (blocks/adrc/discrete_eso.h), which apply the same injections at their hits.
  virtual void Injection(double e, VectorRef injection) const = 0;

 protected:
  // The gain beta_i (i = 1 .. n + 1) an observer of order n derives from the bandwidth w0.
  using GainRule = double (*)(int n, int i, double w0);

  // Declares ports and state from settings that the observer's table has checked; the sizes of
  // beta and x0 are checked here, against the order.
  ExtendedStateObserver(const std::string& type, const EsoSettings& settings, GainRule rule);

 private:
  int order_;
  double b0_;
  Eigen::VectorXd beta_;
  int measurement_;
  int control_;
};

// The binomial coefficient C(n, k) = n! / (k! (n - k)!), as the gain rules use it.
double Binomial(int n, int k);

}  // namespace blocksim
