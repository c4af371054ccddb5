#pragma once
// MinMax: the smallest or largest of its inputs.
//
//   inputs = 1:  y = min_i u_i (or max), over the elements of u (width n; y has width 1)
//   inputs = m:  y_i = min_k u_k,i (or max), element by element (each input and y of width n)
//
// For each output element, every pair (a, b) of its c candidates is a zero crossing
// g = c_a - c_b, and the winner is read from their modes (held since the start of the major
// step): the first candidate that no other beats. The output is continuous; locating the change
// of winner keeps the solver from stepping over the kink.
//
// Ports: inputs u1 .. um (width n each) -> output y (width 1 if m = 1, n otherwise;
// feedthrough from all).

#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct MinMaxSettings {
  std::string function = "max";  // "min" or "max"
  int inputs = 2;                // m
  int width = 1;                 // n
};

class MinMax final : public Block {
 public:
  explicit MinMax(const MinMaxSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  // Candidate `a` of output element `i`.
  double Candidate(const Context& context, int i, int a) const;

  bool max_;
  int candidates_;  // per output element
  std::vector<int> u_;
};

}  // namespace blocksim
