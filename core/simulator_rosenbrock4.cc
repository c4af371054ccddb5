// rosenbrock4, the stiff solver. Boost 1.74's uBLAS (which rosenbrock4 requires) calls
// std::allocator::construct, removed in C++20, so this one file is compiled as C++17 (see
// core/CMakeLists.txt) and includes only core/stepper.h of the engine, whose types are the same
// in both standards.
//
// A step allocates nothing, like the other solvers' (tests/core/allocation_test.cc). Two places
// in Boost would otherwise allocate a Jacobian-sized matrix every step; both are dealt with here:
//  - uBLAS's debug self-check of the LU factorisation copies the matrix and multiplies L U back,
//    in every build without NDEBUG: turned off for this file;
//  - rosenbrock4 forms J' = 1 / (gamma h) I - J with matrix::operator+=, which evaluates into a
//    temporary matrix in case the right-hand side reads the matrix it updates. Its right-hand
//    side, a scaled identity, never does, so that one operator+= is specialised below to add in
//    place.

#define BOOST_UBLAS_TYPE_CHECK 0

#include <algorithm>
#include <boost/core/ref.hpp>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_controller.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_dense_output.hpp>
#include <cmath>
#include <limits>

#include "core/stepper.h"

namespace boost::numeric::ublas {

using ScaledIdentity =
    matrix_binary_scalar1_traits<const double, identity_matrix<double>,
                                 scalar_multiplies<double, double>>::expression_type;

template <>
template <>
inline matrix<double>& matrix<double>::operator+=(const matrix_expression<ScaledIdentity>& ae) {
  return plus_assign(ae);
}

}  // namespace boost::numeric::ublas

namespace blocksim {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// rosenbrock4's controller, counting the trial steps its error control refuses (a step refused
// only for being longer than max_step, before any error estimate, is not counted).
class CountingController : public odeint::rosenbrock4_controller<odeint::rosenbrock4<double>> {
 public:
  CountingController(double atol, double rtol, double max_step, long* rejected)
      : rosenbrock4_controller(atol, rtol, max_step), max_step_(max_step), rejected_(rejected) {}

  // The overload the dense-output stepper calls.
  template <class System>
  odeint::controlled_step_result try_step(System system, const state_type& x, time_type& t,
                                          state_type& out, time_type& step) {
    const bool too_long = max_step_ != 0 && step > max_step_;
    const odeint::controlled_step_result result =
        rosenbrock4_controller::try_step(system, x, t, out, step);
    if (result == odeint::fail && !too_long) ++*rejected_;
    return result;
  }

 private:
  double max_step_;
  long* rejected_;
};

// rosenbrock4 needs the Jacobian: here by forward differences of the model's right-hand side.
class Rosenbrock4Stepper final : public Stepper {
 public:
  using Vector = boost::numeric::ublas::vector<double>;
  using Matrix = boost::numeric::ublas::matrix<double>;

  Rosenbrock4Stepper(RightHandSide system, const SimulatorConfig& config)
      : functions_{system, {}, {}, {}},
        controller_(config.atol, config.rtol, config.max_step, &rejected_steps_),
        dense_(boost::ref(controller_)),
        next_step_(config.step),
        atol_(config.atol),
        rtol_(config.rtol) {}

  void Reset(double time, const State& state) override {
    functions_.Resize(state.size());
    interpolated_.resize(state.size());
    std::copy(state.begin(), state.end(), interpolated_.begin());
    current_ = state;
    // odeint sizes its temporaries on the first step (the stepper's, the controller's, the dense
    // output's); sized here, no step allocates. A warm-up step would do it too, but would leave
    // its error in the controller's memory, which steers the next step's size.
    controller_.stepper().adjust_size(interpolated_);
    dense_.adjust_size(interpolated_);  // the controller's and its own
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

  // Scaled as rosenbrock4's controller scales it: |err_i| / (atol + rtol max(|x_i|, |x_i new|)).
  bool ScaledErrors(State& scaled) override {
    const double start = dense_.previous_time();
    const Vector& x = dense_.previous_state();
    end_.resize(x.size());
    error_.resize(x.size());
    plain_.do_step(std::make_pair(Derivatives{&functions_}, Jacobian{&functions_}), x, start, end_,
                   dense_.current_time() - start, error_);
    scaled.resize(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
      scaled[i] =
          std::abs(error_[i]) / (atol_ + rtol_ * std::max(std::abs(x[i]), std::abs(end_[i])));
    }
    return true;
  }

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
  // The dense output steps through the controller by reference, so that Reset can reach it.
  CountingController controller_;
  odeint::rosenbrock4_dense_output<boost::reference_wrapper<CountingController>> dense_;
  double next_step_;
  State current_;
  Vector interpolated_;
  // For ScaledErrors only.
  double atol_, rtol_;
  odeint::rosenbrock4<double> plain_;
  Vector end_, error_;
};

}  // namespace

std::unique_ptr<Stepper> MakeRosenbrock4Stepper(const SimulatorConfig& config,
                                                RightHandSide system) {
  return std::make_unique<Rosenbrock4Stepper>(system, config);
}

}  // namespace blocksim
