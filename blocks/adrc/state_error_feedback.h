#pragma once
// The shape of a second-order state error feedback (SEF): the errors between the tracking
// differentiator's (z1, z2) and the observer's estimates of the same quantities,
//
//   e1 = z1 - xhat1,   e2 = z2 - xhat2,
//
// make the control u0 = law(e1, e2). The errors are reference minus estimate: the paper writes
// e = x - z (Section 5), which with positive gains would be positive feedback.
//
// Ports: inputs z1, z2 (from the TD) and xhat (the observer's estimate, width 3 for a
// second-order plant; elements 1 and 2 are used, the disturbance estimate is the control law's);
// output u0, direct feedthrough of all three.

#include <string>

#include "core/block.h"

namespace blocksim {

class StateErrorFeedback : public Block {
 public:
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

  virtual double Law(double e1, double e2) const = 0;

 protected:
  explicit StateErrorFeedback(const std::string& type);

 private:
  int tracked_;
  int derivative_;
  int estimate_;
};

}  // namespace blocksim
