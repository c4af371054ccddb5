#pragma once
// Sond: second-order nonlinear differentiator, the paper's tracking differentiator (Section 5,
// its ref. [43]).
//
//   z1' = z2
//   z2' = -sigma^2 [ a tanh(b (z1 - r) / c) + (1 - a) (z1 - r) ] - sigma z2
//
// The paper names SOND and gives its parameters (a = 0.97893, b = 5.58718, c = 8.38639,
// sigma = 26.5, Section 6) but not its equations, and the reference's equations are not
// available. The law above is a reconstruction from the reference's abstract, which describes a
// tanh term combined with a linear term: it tracks a constant r without offset (the bracket is
// zero only at z1 = r), behaves like the linear TD sigma^2 (z1 - r) with gain
// a b / c + 1 - a near the target, and saturates its tanh part for large errors. It is
// uncertain: replacing it by the linear TD (LinearTd with zeta = 0.5, which is this law with
// a = 0) changes the paper's closed-loop ITAE by up to about 12 %. The paper's set is in
// models/eadrc_nleso.xml and models/eadrc_leso.xml; the library has no defaults for it.
//
// Ports: input r; outputs z1 and z2 from the state only (see tracking_differentiator.h).

#include <limits>
#include <vector>

#include "blocks/adrc/tracking_differentiator.h"
#include "core/block_type.h"

namespace blocksim {

// a, b, c and sigma have no neutral values: each is required.
struct SondSettings {
  double a = std::numeric_limits<double>::quiet_NaN();      // weight of the tanh term, 0..1
  double b = std::numeric_limits<double>::quiet_NaN();      // slope factor inside tanh
  double c = std::numeric_limits<double>::quiet_NaN();      // error scale inside tanh
  double sigma = std::numeric_limits<double>::quiet_NaN();  // speed factor [1/s]
  std::vector<double> z0 = {0, 0};
};

// The fields of the Sond's table, for a settings struct derived from SondSettings (Sond's and
// DiscreteSond's).
template <class Settings>
std::vector<ParameterField<Settings>> SondFields() {
  using S = SondSettings;
  return {Field<Settings>("a", &S::a, "", "weight of the tanh term against the linear term, 0..1")
              .Rule(InRange(0, 1))
              .Required(),
          Field<Settings>("b", &S::b, "", "slope factor inside tanh").Rule(Positive()).Required(),
          Field<Settings>("c", &S::c, "", "error scale inside tanh").Rule(Positive()).Required(),
          Field<Settings>("sigma", &S::sigma, "1/s", "speed factor: larger tracks faster")
              .Rule(Positive())
              .Required(),
          InitialStateField<Settings>()};
}

class Sond final : public TrackingDifferentiator {
 public:
  explicit Sond(const SondSettings& settings);
  // The same differentiator inside another block type (DiscreteSond), whose errors name that
  // type; `settings` must obey this block's table (that type's table repeats its fields).
  Sond(const SondSettings& settings, const std::string& block_type);
  static BlockType Describe();

  double Acceleration(double error, double z2) const override;

 private:
  SondSettings settings_;
};

}  // namespace blocksim
