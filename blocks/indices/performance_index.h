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
// Ports: output J (the running value; a performance index, OutputRole::kPerformanceIndex) from
// the state only; inputs are each index's.

#include <vector>

#include "core/block.h"
#include "core/parameter_table.h"

namespace blocksim {

struct IndexWindow {
  double t_start = 0;      // [s]
  double t_stop = kNever;  // [s]; infinity: no end
};

// The window's fields, which every index's table holds.
template <class Settings>
std::vector<ParameterField<Settings>> WindowFields() {
  return {Field<Settings>("t_start", &IndexWindow::t_start, "s", "integrate from this time on"),
          Field<Settings>("t_stop", &IndexWindow::t_stop, "s",
                          "integrate until this time; inf: to the end")
              .Rule(NotNan())};
}

class PerformanceIndex : public Block {
 public:
  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  double NextTimeEvent(double time) const override;

  // f: the integrand inside the window.
  virtual double Integrand(const Context& context) const = 0;

 protected:
  // `window` has been checked by the index's table; t_stop after t_start is checked here.
  PerformanceIndex(const std::string& type, const IndexWindow& window);

 private:
  IndexWindow window_;
  bool has_stop_;
};

// The indices of a tracking error e = r - y (IAE, ISE, ITAE): inputs r (reference) and y
// (output).
class TrackingErrorIndex : public PerformanceIndex {
 protected:
  TrackingErrorIndex(const std::string& type, const IndexWindow& window);

  double Error(const Context& context) const {
    return context.input_value(reference_) - context.input_value(output_);
  }

 private:
  int reference_;
  int output_;
};

}  // namespace blocksim
