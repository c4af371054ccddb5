#pragma once
// Port declarations. A port carries a fixed-width vector of doubles and a unit; an empty unit
// matches any unit when ports are connected.

#include <string>
#include <vector>

namespace blocksim {

struct InputPort {
  std::string name;
  int width = 1;
  std::string unit;
};

// Which inputs an output reads directly (its value at time t needs those inputs at time t).
// An output computed from state alone has no feedthrough, which is what lets an observer sit in
// a feedback loop without forming an algebraic loop.
class Feedthrough {
 public:
  static Feedthrough None() { return Feedthrough(false, {}); }
  static Feedthrough All() { return Feedthrough(true, {}); }
  static Feedthrough Of(std::vector<int> inputs) { return Feedthrough(false, std::move(inputs)); }

  bool DependsOn(int input) const;
  bool all() const { return all_; }

 private:
  Feedthrough(bool all, std::vector<int> inputs) : all_(all), inputs_(std::move(inputs)) {}

  bool all_;
  std::vector<int> inputs_;
};

// What an output stands for beyond its value. A performance index (ITAE, ISU) is a figure of
// merit of the whole run: its value at the end of a run is reported in metrics.json and by
// studies.
enum class OutputRole { kSignal, kPerformanceIndex };

struct OutputPort {
  std::string name;
  int width = 1;
  std::string unit;
  Feedthrough feedthrough = Feedthrough::None();
  OutputRole role = OutputRole::kSignal;
};

// Sample period and offset of a block's discrete state: hits at offset + k * period.
struct SampleTime {
  double period = 0;
  double offset = 0;
};

}  // namespace blocksim
