#include "core/block.h"

#include <stdexcept>

namespace blocksim {
namespace {

template <class Port>
int FindPort(const std::vector<Port>& ports, std::string_view name) {
  for (size_t i = 0; i < ports.size(); ++i) {
    if (ports[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> NamesOrIndices(std::vector<std::string> names, Eigen::Index size) {
  if (names.empty()) {
    for (Eigen::Index i = 0; i < size; ++i) names.push_back("x" + std::to_string(i + 1));
  }
  if (static_cast<Eigen::Index>(names.size()) != size) {
    throw std::logic_error("state names and initial state differ in size");
  }
  return names;
}

}  // namespace

bool Feedthrough::DependsOn(int input) const {
  if (all_) return true;
  for (int i : inputs_) {
    if (i == input) return true;
  }
  return false;
}

int Block::FindInput(std::string_view name) const { return FindPort(inputs_, name); }
int Block::FindOutput(std::string_view name) const { return FindPort(outputs_, name); }

void Block::CalcDerivatives(const Context&, VectorRef) const {}
void Block::CalcDiscreteUpdate(const Context&, VectorRef) const {}
void Block::CalcZeroCrossings(const Context&, VectorRef) const {}
bool Block::CalcStateReset(const Context&, VectorRef) const { return false; }
double Block::NextTimeEvent(double) const { return kNever; }
std::unique_ptr<Workspace> Block::MakeWorkspace() const { return nullptr; }
bool Block::AdvanceMajorStep(const Context&) const { return false; }

int Block::DeclareInput(std::string name, int width, std::string unit) {
  if (width < 1) throw std::logic_error("input '" + name + "' needs a width of at least 1");
  inputs_.push_back({std::move(name), width, std::move(unit)});
  return num_inputs() - 1;
}

int Block::DeclareOutput(std::string name, int width, std::string unit, Feedthrough feedthrough,
                         OutputRole role) {
  if (width < 1) throw std::logic_error("output '" + name + "' needs a width of at least 1");
  outputs_.push_back({std::move(name), width, std::move(unit), std::move(feedthrough), role});
  return num_outputs() - 1;
}

void Block::DeclareContinuousState(Eigen::VectorXd initial, std::vector<std::string> names) {
  x_names_ = NamesOrIndices(std::move(names), initial.size());
  x0_ = std::move(initial);
}

void Block::DeclareDiscreteState(Eigen::VectorXd initial, SampleTime sample_time,
                                 std::vector<std::string> names) {
  if (!(sample_time.period > 0)) throw std::logic_error("a sample period must be positive");
  xd_names_ = NamesOrIndices(std::move(names), initial.size());
  xd0_ = std::move(initial);
  sample_time_ = sample_time;
}

void Block::DeclareZeroCrossings(int count) { num_zero_crossings_ = count; }

}  // namespace blocksim
