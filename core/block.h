#pragma once
// The block contract. A block is a pure function of (time, its declared states, its inputs, its
// parameters): it declares its ports, states and zero crossings once, in its constructor, and
// its Calc* methods are const. Everything that changes during a run lives in the declared state,
// so adaptive solvers may evaluate a block at trial points and throw them away.
//
// A block that must remember more than a state vector can hold (a transport delay's input
// history, a relay's side, a compiled expression's variables) asks for a workspace: the engine
// makes one per block per run, passes it through the context, and lets the block change what it
// remembers only in AdvanceMajorStep, at accepted major steps, never at trial points.

#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/context.h"
#include "core/eigen_types.h"
#include "core/port.h"

namespace blocksim {

// A run's private memory for one block (see above). Reset returns it to the run's start.
class Workspace {
 public:
  virtual ~Workspace() = default;
  virtual void Reset() {}
};

class Block {
 public:
  virtual ~Block() = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  // The registered type name ("Gain", "Nleso").
  const std::string& type() const { return type_; }

  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  const InputPort& input_port(int index) const { return inputs_.at(index); }
  const OutputPort& output_port(int index) const { return outputs_.at(index); }
  // The index of the named port, or -1.
  int FindInput(std::string_view name) const;
  int FindOutput(std::string_view name) const;

  int continuous_state_size() const { return static_cast<int>(x0_.size()); }
  const Eigen::VectorXd& continuous_initial_state() const { return x0_; }
  const std::vector<std::string>& continuous_state_names() const { return x_names_; }

  int discrete_state_size() const { return static_cast<int>(xd0_.size()); }
  const Eigen::VectorXd& discrete_initial_state() const { return xd0_; }
  const std::vector<std::string>& discrete_state_names() const { return xd_names_; }
  const SampleTime& sample_time() const { return sample_time_; }

  int num_zero_crossings() const { return num_zero_crossings_; }
  // Whether the block may change its continuous state at an event (CalcStateReset).
  bool has_state_reset() const { return has_state_reset_; }

  // Writes output `port` at the context's point. Reads only the inputs the port declares as
  // feedthrough (the engine orders evaluation by that declaration).
  virtual void CalcOutput(int port, const Context& context, VectorRef output) const = 0;

  // Writes the time derivative of the continuous state.
  virtual void CalcDerivatives(const Context& context, VectorRef derivatives) const;

  // Writes the discrete state that holds from this sample hit until the next.
  virtual void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const;

  // Writes the zero-crossing functions; the engine locates sign changes inside a step.
  virtual void CalcZeroCrossings(const Context& context, VectorRef functions) const;

  // The reset map: called at a major step at which one of the block's zero crossings changed
  // mode (context.previous_mode() holds the modes before), after the modes are updated. `state`
  // starts as the block's continuous state; a block that jumps overwrites it and returns true.
  // The engine then evaluates again and restarts the solver from the new state.
  virtual bool CalcStateReset(const Context& context, VectorRef state) const;

  // The first time strictly after `time` at which the block switches by itself (a step's switch
  // time), so that a major step lands on it; infinity when there is none.
  virtual double NextTimeEvent(double time) const;

  // This block's workspace for one run, or nullptr when it needs none (most blocks).
  virtual std::unique_ptr<Workspace> MakeWorkspace() const;

  // Called at every major step's time with the inputs settled, before the discrete updates are
  // committed; the only place a block may change its workspace. Returns whether the block's
  // outputs changed (the engine then evaluates outputs again and restarts the solver).
  virtual bool AdvanceMajorStep(const Context& context) const;

 protected:
  explicit Block(std::string type) : type_(std::move(type)) {}

  // Each returns the new port's index.
  int DeclareInput(std::string name, int width = 1, std::string unit = "");
  int DeclareOutput(std::string name, int width, std::string unit, Feedthrough feedthrough,
                    OutputRole role = OutputRole::kSignal);

  void DeclareContinuousState(Eigen::VectorXd initial, std::vector<std::string> names = {});
  void DeclareDiscreteState(Eigen::VectorXd initial, SampleTime sample_time,
                            std::vector<std::string> names = {});
  void DeclareZeroCrossings(int count);
  // The block overrides CalcStateReset; it needs continuous states and zero crossings.
  void DeclareStateReset() { has_state_reset_ = true; }

 private:
  std::string type_;
  std::vector<InputPort> inputs_;
  std::vector<OutputPort> outputs_;
  Eigen::VectorXd x0_;
  std::vector<std::string> x_names_;
  Eigen::VectorXd xd0_;
  std::vector<std::string> xd_names_;
  SampleTime sample_time_;
  int num_zero_crossings_ = 0;
  bool has_state_reset_ = false;
};

inline constexpr double kNever = std::numeric_limits<double>::infinity();

}  // namespace blocksim
