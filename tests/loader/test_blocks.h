#pragma once
// A small registry of blocks for the loader tests, one per parameter kind the loader converts,
// so that the loader is tested without depending on the standard library of blocks.
//
//   Gain        y = k u                          k: number (required)
//   Integrator  dx/dt = u, y = x, x(0) = x0      x0: number (default 0)
//   Sum         y = sum_i s_i u_i                signs: text, one '+' or '-' per input ("++")
//   Polynomial  y = sum_i c_i u^i                c: vector (required)
//   Repeat      y = (u, ..., u), width n         n: integer (default 1)
//   Noise       y = mean (a stand-in: records the seed it was given)
//               mean: number (default 0), seed: integer (default 0)

#include <vector>

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim::loader_test {

class TestGain final : public Block {
 public:
  explicit TestGain(double k);
  double k() const { return k_; }
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  double k_;
};

class TestIntegrator final : public Block {
 public:
  explicit TestIntegrator(double x0);
  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;
};

class TestSum final : public Block {
 public:
  explicit TestSum(const std::string& signs);
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<double> signs_;
};

class TestPolynomial final : public Block {
 public:
  explicit TestPolynomial(std::vector<double> c);
  const std::vector<double>& c() const { return c_; }
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<double> c_;
};

class TestRepeat final : public Block {
 public:
  explicit TestRepeat(int n);
  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

class TestNoise final : public Block {
 public:
  TestNoise(double mean, int seed);
  int seed() const { return seed_; }
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  double mean_;
  int seed_;
};

const BlockRegistry& TestRegistry();

}  // namespace blocksim::loader_test
