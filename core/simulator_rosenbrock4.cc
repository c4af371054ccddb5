// rosenbrock4, the stiff solver. Boost 1.74's uBLAS (which rosenbrock4 requires) calls
// std::allocator::construct, removed in C++20, so this one file is compiled as C++17 (see
// core/CMakeLists.txt) and includes only core/stepper.h of the engine, whose types are the same
// in both standards.

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_controller.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_dense_output.hpp>
#include <cmath>
#include <limits>

#include "core/stepper.h"

namespace blocksim {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// rosenbrock4 needs the Jacobian: here by forward differences of the model's right-hand side.
class Rosenbrock4Stepper final : public Stepper {
 public:
  using Vector = boost::numeric::ublas::vector<double>;
  using Matrix = boost::numeric::ublas::matrix<double>;

  Rosenbrock4Stepper(RightHandSide system, const SimulatorConfig& config)
      : functions_{system, {}, {}, {}},
        dense_(odeint::make_dense_output(config.atol, config.rtol, config.max_step,
                                         odeint::rosenbrock4<double>())),
        next_step_(config.step) {}

  void Reset(double time, const State& state) override {
    functions_.Resize(state.size());
    interpolated_.resize(state.size());
    std::copy(state.begin(), state.end(), interpolated_.begin());
    current_ = state;
    dense_.initialize(interpolated_, time, next_step_);
  }

  double Step(double limit) override {
    const double end =
        DenseStepUpTo(dense_, std::make_pair(Derivatives{&functions_}, Jacobian{&functions_}),
                      limit, interpolated_, next_step_);
    const Vector& x = dense_.current_state();
    std::copy(x.begin(), x.end(), current_.begin());
    return end;
  }

  const State& state() const override { return current_; }

  void StateAt(double time, State& state) override {
    dense_.calc_state(time, interpolated_);
    std::copy(interpolated_.begin(), interpolated_.end(), state.begin());
  }

 private:
  // Buffers shared by the right-hand side and the Jacobian, which odeint copies by value.
  struct Functions {
    RightHandSide system;
    Vector shifted, base, shifted_dxdt;

    void Resize(size_t n) {
      shifted.resize(n);
      base.resize(n);
      shifted_dxdt.resize(n);
    }
    void Evaluate(const Vector& x, Vector& dxdt, double t) {
      system.Evaluate(&x.data()[0], &dxdt.data()[0], t);
    }
  };
  struct Derivatives {
    Functions* f;
    void operator()(const Vector& x, Vector& dxdt, double t) const { f->Evaluate(x, dxdt, t); }
  };
  struct Jacobian {
    Functions* f;
    void operator()(const Vector& x, Matrix& jacobian, double t, Vector& dfdt) const {
      const size_t n = x.size();
      f->Evaluate(x, f->base, t);
      f->shifted = x;
      for (size_t j = 0; j < n; ++j) {
        const double h =
            std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x[j]));
        f->shifted[j] = x[j] + h;
        f->Evaluate(f->shifted, f->shifted_dxdt, t);
        for (size_t i = 0; i < n; ++i) jacobian(i, j) = (f->shifted_dxdt[i] - f->base[i]) / h;
        f->shifted[j] = x[j];
      }
      const double ht =
          std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(t));
      f->Evaluate(x, f->shifted_dxdt, t + ht);
      for (size_t i = 0; i < n; ++i) dfdt[i] = (f->shifted_dxdt[i] - f->base[i]) / ht;
    }
  };

  Functions functions_;
  odeint::result_of::make_dense_output<odeint::rosenbrock4<double>>::type dense_;
  double next_step_;
  State current_;
  Vector interpolated_;
};

}  // namespace

std::unique_ptr<Stepper> MakeRosenbrock4Stepper(const SimulatorConfig& config,
                                                RightHandSide system) {
  return std::make_unique<Rosenbrock4Stepper>(system, config);
}

}  // namespace blocksim
