#include "tests/loader/test_blocks.h"

#include <cmath>

namespace blocksim::loader_test {

TestGain::TestGain(double k) : Block("Gain"), k_(k) {
  DeclareInput("u");
  DeclareOutput("y", 1, "", Feedthrough::All());
}

void TestGain::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = k_ * context.input_value(0);
}

TestIntegrator::TestIntegrator(double x0) : Block("Integrator") {
  DeclareInput("u");
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareContinuousState(Eigen::VectorXd::Constant(1, x0), {"x"});
}

void TestIntegrator::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.continuous_state()[0];
}

void TestIntegrator::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives[0] = context.input_value(0);
}

TestSum::TestSum(const std::string& signs) : Block("Sum") {
  for (const char sign : signs) {
    if (sign != '+' && sign != '-') throw ParameterError("signs", "signs must be '+' or '-'");
    signs_.push_back(sign == '+' ? 1.0 : -1.0);
    DeclareInput("u" + std::to_string(signs_.size()));
  }
  DeclareOutput("y", 1, "", Feedthrough::All());
}

void TestSum::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = 0;
  for (size_t i = 0; i < signs_.size(); ++i) {
    output[0] += signs_[i] * context.input_value(static_cast<int>(i));
  }
}

TestPolynomial::TestPolynomial(std::vector<double> c) : Block("Polynomial"), c_(std::move(c)) {
  DeclareInput("u");
  DeclareOutput("y", 1, "", Feedthrough::All());
}

void TestPolynomial::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = 0;
  for (size_t i = 0; i < c_.size(); ++i) {
    output[0] += c_[i] * std::pow(context.input_value(0), static_cast<double>(i));
  }
}

TestRepeat::TestRepeat(int n) : Block("Repeat") {
  if (n < 1) throw ParameterError("n", "n must be at least 1");
  DeclareInput("u");
  DeclareOutput("y", n, "", Feedthrough::All());
}

void TestRepeat::CalcOutput(int, const Context& context, VectorRef output) const {
  output.setConstant(context.input_value(0));
}

TestNoise::TestNoise(double mean, int seed) : Block("Noise"), mean_(mean), seed_(seed) {
  DeclareOutput("y", 1, "", Feedthrough::None());
}

void TestNoise::CalcOutput(int, const Context&, VectorRef output) const { output[0] = mean_; }

const BlockRegistry& TestRegistry() {
  static const BlockRegistry registry = [] {
    BlockRegistry r;
    r.Add({"Gain",
           "math",
           "y = k u",
           "y = k u",
           {Number("k", std::nullopt, "", "the gain")},
           [](const Parameters& p) { return std::make_unique<TestGain>(p.GetNumber("k")); }});
    r.Add(
        {"Integrator",
         "math",
         "dx/dt = u",
         "dx/dt = u, y = x",
         {Number("x0", 0.0, "", "initial state")},
         [](const Parameters& p) { return std::make_unique<TestIntegrator>(p.GetNumber("x0")); }});
    r.Add({"Sum",
           "math",
           "signed sum",
           "y = sum s_i u_i",
           {Text("signs", std::string("++"), "one sign per input")},
           [](const Parameters& p) { return std::make_unique<TestSum>(p.GetText("signs")); }});
    r.Add({"Polynomial",
           "math",
           "polynomial in u",
           "y = sum c_i u^i",
           {Vector("c", std::nullopt, "", "coefficients, constant first")},
           [](const Parameters& p) { return std::make_unique<TestPolynomial>(p.GetVector("c")); }});
    r.Add({"Repeat",
           "math",
           "fans a scalar out",
           "y_i = u",
           {Integer("n", 1, "output width")},
           [](const Parameters& p) { return std::make_unique<TestRepeat>(p.GetInteger("n")); }});
    r.Add({"Noise",
           "sources",
           "seeded source",
           "y = mean",
           {Number("mean", 0.0, "", "output"), Integer("seed", 0, "random seed")},
           [](const Parameters& p) {
             return std::make_unique<TestNoise>(p.GetNumber("mean"), p.GetInteger("seed"));
           }});
    return r;
  }();
  return registry;
}

}  // namespace blocksim::loader_test
