#pragma once
// Small blocks that only the simulation tests need: a source given by a function of time, an
// exact second-order plant for the observers, and an energy audit for the motor.

#include <cmath>
#include <functional>
#include <utility>

#include "blocks/plants/pmdc_motor.h"
#include "core/block.h"
#include "core/sgn.h"

namespace blocksim::testing {

// y = f(t), smooth in t (no events), unit as given.
class FunctionSource final : public Block {
 public:
  explicit FunctionSource(std::function<double(double)> f, std::string unit = "")
      : Block("FunctionSource"), f_(std::move(f)) {
    DeclareOutput("y", 1, std::move(unit), Feedthrough::None());
  }
  void CalcOutput(int, const Context& context, VectorRef output) const override {
    output[0] = f_(context.time());
  }

 private:
  std::function<double(double)> f_;
};

// The plant an order-2 ESO assumes, exactly: y'' = b0 u + d with constant d. Outputs y and the
// true extended state x = (y, y', d).
class ExactSecondOrderPlant final : public Block {
 public:
  ExactSecondOrderPlant(double b0, double d, double y0, double dy0)
      : Block("ExactSecondOrderPlant"), b0_(b0), d_(d) {
    DeclareInput("u");
    DeclareOutput("y", 1, "", Feedthrough::None());
    DeclareOutput("x", 3, "", Feedthrough::None());
    DeclareContinuousState(Eigen::Vector2d(y0, dy0));
  }
  void CalcOutput(int port, const Context& context, VectorRef output) const override {
    const auto x = context.continuous_state();
    if (port == 0) {
      output[0] = x[0];
    } else {
      output << x[0], x[1], d_;
    }
  }
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override {
    derivatives << context.continuous_state()[1], b0_ * context.input_value(0) + d_;
  }

 private:
  double b0_, d_;
};

// Integrates the motor's power balance with the solver, from the motor's ports:
//   balance' = v i - R i^2 - b w^2 - (T_ext / N) w - (Fc / N) |w| + (Kt - Kb) w i,
// so that balance(T) = E(T) - E(0), E = J w^2 / 2 + L i^2 / 2. The friction uses the live |w|,
// independent of the motor's mode. The (Kt - Kb) w i term is the power the constants do not
// conserve: with Kt = Kb (SI units) the motor converts power losslessly, and the paper's
// Kt = 1.1882, Kb = 1.185 differ by 0.27 %.
class MotorEnergyAudit final : public Block {
 public:
  MotorEnergyAudit(const PmdcConstants& c, double Fc) : Block("MotorEnergyAudit"), c_(c), Fc_(Fc) {
    DeclareInput("v");
    DeclareInput("T_ext");
    DeclareInput("w");
    DeclareInput("i");
    DeclareOutput("balance", 1, "J", Feedthrough::None());
    DeclareContinuousState(Eigen::VectorXd::Zero(1));
  }
  void CalcOutput(int, const Context& context, VectorRef output) const override {
    output[0] = context.continuous_state()[0];
  }
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override {
    const double v = context.input_value(0), t_ext = context.input_value(1);
    const double w = context.input_value(2), i = context.input_value(3);
    derivatives[0] = v * i - c_.R * i * i - c_.b * w * w - t_ext / c_.N * w -
                     Fc_ / c_.N * std::abs(w) + (c_.Kt - c_.Kb) * w * i;
  }

 private:
  PmdcConstants c_;
  double Fc_;
};

}  // namespace blocksim::testing
