#pragma once
// The shape every integral performance index shares: a continuous state J that the solver
// integrates along with the plant, so an index is as accurate as the simulation itself,
//
//   J' = f(t, inputs)   for t_start <= t < t_stop,   0 outside,   J(0) = 0,
//
// where the integrand f distinguishes ITAE, IAE, ISE and ISU. The window edges are time events
// (major steps land on them) and zero crossings g = t - t_start, g = t - t_stop, whose modes
// decide whether the integrand is on: a solver stage evaluated exactly at an edge then belongs
// to the step it is part of, which the live time alone cannot tell.
//
// Ports: output J (the running value) from the state only; inputs are each index's.

#include <vector>

#include "core/block.h"
#include "core/parameters.h"

namespace blocksim {

class ParameterRules;

struct IndexWindow {
  double t_start = 0;      // [s]
  double t_stop = kNever;  // [s]; infinity: no end
};

class PerformanceIndex : public Block {
 public:
  static constexpr int kValue = 0;  // output J

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  double NextTimeEvent(double time) const override;

  // f: the integrand inside the window.
  virtual double Integrand(const Context& context) const = 0;

  static std::vector<ParameterSpec> WindowSpecs();
  static IndexWindow WindowFrom(const Parameters& parameters);

 protected:
  PerformanceIndex(const ParameterRules& rules, const IndexWindow& window);

 private:
  IndexWindow window_;
  bool has_stop_;
};

}  // namespace blocksim
