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

#include <string>
#include <vector>

#include "blocks/plants/pmdc_constants.h"
#include "core/block.h"
#include "core/parameters.h"

namespace blocksim {

class ParameterRules;

struct EsoSettings {
  int order = 2;                  // n, the plant's relative degree; the observer has n + 1 states
  double w0 = 35;                 // bandwidth [rad/s], the source of the gains when beta is empty
  std::vector<double> beta = {};  // gains beta_1 .. beta_{n+1}; empty: from w0
  double b0 = PmdcConstants{}.InputGain();  // input gain (the paper's motor: Kt / (L J N))
  std::vector<double> x0 = {};              // xhat(0); empty: zeros
};

class ExtendedStateObserver : public Block {
 public:
  static constexpr int kMeasurement = 0;  // input y
  static constexpr int kControl = 1;      // input u
  static constexpr int kEstimate = 0;     // output xhat

  int order() const { return order_; }
  double b0() const { return b0_; }
  const Eigen::VectorXd& beta() const { return beta_; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

  // The parameters every ESO has (order, w0, beta, b0, x0); `beta_rule` documents the gain rule.
  static std::vector<ParameterSpec> CommonSpecs(const std::string& beta_rule);
  static EsoSettings CommonSettings(const Parameters& parameters);

 protected:
  // The gain beta_i (i = 1 .. n + 1) an observer of order n derives from the bandwidth w0.
  using GainRule = double (*)(int n, int i, double w0);

  // Checks the settings against `rules` and declares ports and state.
  ExtendedStateObserver(const ParameterRules& rules, const EsoSettings& settings, GainRule rule);

  // Writes h_i(e), i = 1 .. n + 1, into `injection`.
  virtual void Injection(double e, VectorRef injection) const = 0;

 private:
  int order_;
  double b0_;
  Eigen::VectorXd beta_;
};

// The binomial coefficient C(n, k) = n! / (k! (n - k)!), as the gain rules use it.
double Binomial(int n, int k);

}  // namespace blocksim
