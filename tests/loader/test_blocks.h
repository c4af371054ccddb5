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
//               mean: number (default 0), seed: seed (default 0)

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim::loader_test {

struct TestGainSettings {
  double k = std::numeric_limits<double>::quiet_NaN();  // required
};

class TestGain final : public Block {
 public:
  explicit TestGain(const TestGainSettings& settings);
  static BlockType Describe();
  double k() const { return settings_.k; }
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  TestGainSettings settings_;
  int u_;
};

struct TestIntegratorSettings {
  double x0 = 0;
};

class TestIntegrator final : public Block {
 public:
  explicit TestIntegrator(const TestIntegratorSettings& settings);
  static BlockType Describe();
  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

 private:
  int u_;
};

struct TestSumSettings {
  std::string signs = "++";
};

class TestSum final : public Block {
 public:
  explicit TestSum(const TestSumSettings& settings);
  static BlockType Describe();
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<double> signs_;
  std::vector<int> inputs_;  // u_i, which signs_[i] multiplies
};

struct TestPolynomialSettings {
  std::vector<double> c = {};  // required
};

class TestPolynomial final : public Block {
 public:
  explicit TestPolynomial(const TestPolynomialSettings& settings);
  static BlockType Describe();
  const std::vector<double>& c() const { return settings_.c; }
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  TestPolynomialSettings settings_;
  int u_;
};

struct TestRepeatSettings {
  int n = 1;
};

class TestRepeat final : public Block {
 public:
  explicit TestRepeat(const TestRepeatSettings& settings);
  static BlockType Describe();
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  int u_;
};

struct TestNoiseSettings {
  double mean = 0;
  std::uint64_t seed = 0;
};

class TestNoise final : public Block {
 public:
  explicit TestNoise(const TestNoiseSettings& settings);
  static BlockType Describe();
  std::uint64_t seed() const { return settings_.seed; }
  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  TestNoiseSettings settings_;
};

const BlockRegistry& TestRegistry();

}  // namespace blocksim::loader_test
