#pragma once
// The shape every second-order tracking differentiator (TD) shares: z1 tracks the reference r
// and z2 is its derivative,
//
//   z1' = z2
//   z2' = a(z1 - r, z2)
//
// where the acceleration law a is what distinguishes SOND, the linear TD and Han's fhan TD.
//
// Ports: input r; outputs z1 (tracked reference, unit of r) and z2 (its derivative, unit of r
// per second), both from the state only, so a TD adds no direct feedthrough.

#include <string>
#include <vector>

#include "core/block.h"
#include "core/parameter_table.h"

namespace blocksim {

// The "z0" field every TD's table holds, for the member z0 = (z1(0), z2(0)) of its settings.
template <class Settings>
ParameterField<Settings> InitialStateField() {
  return Field<Settings>("z0", &Settings::z0, "", "initial state (z1(0), z2(0))");
}

class TrackingDifferentiator : public Block {
 public:
  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

  // The acceleration law: z2' for the tracking error z1 - r and the rate z2.
  virtual double Acceleration(double error, double z2) const = 0;

 protected:
  // `z0` = (z1(0), z2(0)), checked by the TD's table; its size is checked here.
  TrackingDifferentiator(const std::string& type, const std::vector<double>& z0);

 private:
  int reference_;
  int tracked_;
};

}  // namespace blocksim
