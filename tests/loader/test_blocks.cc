#include "tests/loader/test_blocks.h"

#include <cmath>

namespace blocksim::loader_test {
namespace {

const ParameterTable<TestGainSettings>& GainTable() {
  static const ParameterTable<TestGainSettings> table(
      "Gain", {Field("k", &TestGainSettings::k, "", "the gain").Required()});
  return table;
}

const ParameterTable<TestIntegratorSettings>& IntegratorTable() {
  static const ParameterTable<TestIntegratorSettings> table(
      "Integrator", {Field("x0", &TestIntegratorSettings::x0, "", "initial state")});
  return table;
}

const ParameterTable<TestSumSettings>& SumTable() {
  static const ParameterTable<TestSumSettings> table(
      "Sum", {Field("signs", &TestSumSettings::signs, "", "one sign per input")});
  return table;
}

const ParameterTable<TestPolynomialSettings>& PolynomialTable() {
  static const ParameterTable<TestPolynomialSettings> table(
      "Polynomial",
      {Field("c", &TestPolynomialSettings::c, "", "coefficients, constant first").Required()});
  return table;
}

const ParameterTable<TestRepeatSettings>& RepeatTable() {
  static const ParameterTable<TestRepeatSettings> table(
      "Repeat", {Field("n", &TestRepeatSettings::n, "", "output width").Rule(AtLeast(1))});
  return table;
}

const ParameterTable<TestNoiseSettings>& NoiseTable() {
  static const ParameterTable<TestNoiseSettings> table(
      "Noise", {Field("mean", &TestNoiseSettings::mean, "", "output"),
                Field("seed", &TestNoiseSettings::seed, "", "random seed")});
  return table;
}

}  // namespace

TestGain::TestGain(const TestGainSettings& settings)
    : Block(GainTable().block_type()),
      settings_(GainTable().Check(settings)),
      u_(DeclareInput("u")) {
  DeclareOutput("y", 1, "", Feedthrough::All());
}

BlockType TestGain::Describe() {
  return DescribeBlock<TestGain>(GainTable(), BlockCategory::kMath, "y = k u", "y = k u",
                                 {{"k", 1.0}});
}

void TestGain::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = settings_.k * context.input_value(u_);
}

TestIntegrator::TestIntegrator(const TestIntegratorSettings& settings)
    : Block(IntegratorTable().block_type()), u_(DeclareInput("u")) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareContinuousState(Eigen::VectorXd::Constant(1, IntegratorTable().Check(settings).x0), {"x"});
}

BlockType TestIntegrator::Describe() {
  return DescribeBlock<TestIntegrator>(IntegratorTable(), BlockCategory::kMath, "dx/dt = u",
                                       "dx/dt = u, y = x");
}

void TestIntegrator::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.continuous_state()[0];
}

void TestIntegrator::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives[0] = context.input_value(u_);
}

TestSum::TestSum(const TestSumSettings& settings) : Block(SumTable().block_type()) {
  // The block itself rejects a bad sign, as the loader tests expect of text it is handed.
  for (const char sign : SumTable().Check(settings).signs) {
    if (sign != '+' && sign != '-') throw ParameterError("signs", "signs must be '+' or '-'");
    signs_.push_back(sign == '+' ? 1.0 : -1.0);
    inputs_.push_back(DeclareInput("u" + std::to_string(signs_.size())));
  }
  DeclareOutput("y", 1, "", Feedthrough::All());
}

BlockType TestSum::Describe() {
  return DescribeBlock<TestSum>(SumTable(), BlockCategory::kMath, "signed sum", "y = sum s_i u_i");
}

void TestSum::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = 0;
  for (size_t i = 0; i < signs_.size(); ++i) {
    output[0] += signs_[i] * context.input_value(inputs_[i]);
  }
}

TestPolynomial::TestPolynomial(const TestPolynomialSettings& settings)
    : Block(PolynomialTable().block_type()),
      settings_(PolynomialTable().Check(settings)),
      u_(DeclareInput("u")) {
  DeclareOutput("y", 1, "", Feedthrough::All());
}

BlockType TestPolynomial::Describe() {
  return DescribeBlock<TestPolynomial>(PolynomialTable(), BlockCategory::kMath, "polynomial in u",
                                       "y = sum c_i u^i", {{"c", std::vector<double>{0, 1}}});
}

void TestPolynomial::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = 0;
  for (size_t i = 0; i < settings_.c.size(); ++i) {
    output[0] += settings_.c[i] * std::pow(context.input_value(u_), static_cast<double>(i));
  }
}

TestRepeat::TestRepeat(const TestRepeatSettings& settings)
    : Block(RepeatTable().block_type()), u_(DeclareInput("u")) {
  DeclareOutput("y", RepeatTable().Check(settings).n, "", Feedthrough::All());
}

BlockType TestRepeat::Describe() {
  return DescribeBlock<TestRepeat>(RepeatTable(), BlockCategory::kMath, "fans a scalar out",
                                   "y_i = u");
}

void TestRepeat::CalcOutput(int, const Context& context, VectorRef output) const {
  output.setConstant(context.input_value(u_));
}

TestNoise::TestNoise(const TestNoiseSettings& settings)
    : Block(NoiseTable().block_type()), settings_(NoiseTable().Check(settings)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
}

BlockType TestNoise::Describe() {
  return DescribeBlock<TestNoise>(NoiseTable(), BlockCategory::kSources, "seeded source",
                                  "y = mean");
}

void TestNoise::CalcOutput(int, const Context&, VectorRef output) const {
  output[0] = settings_.mean;
}

const BlockRegistry& TestRegistry() {
  static const BlockRegistry registry = [] {
    BlockRegistry r;
    r.Add(TestGain::Describe());
    r.Add(TestIntegrator::Describe());
    r.Add(TestSum::Describe());
    r.Add(TestPolynomial::Describe());
    r.Add(TestRepeat::Describe());
    r.Add(TestNoise::Describe());
    return r;
  }();
  return registry;
}

}  // namespace blocksim::loader_test
