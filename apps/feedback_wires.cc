#include "apps/feedback_wires.h"

#include <map>
#include <string>

namespace blocksim {
namespace {

// Names no block can have (names hold no '.'), keeping a level's inport and outport of the same
// name apart.
std::string InportUnit(const std::string& name) { return "in." + name; }
std::string OutportUnit(const std::string& name) { return "out." + name; }

// The block or boundary port a connection end belongs to.
std::string Unit(const std::string& reference, bool source) {
  const size_t dot = reference.rfind('.');
  if (dot != std::string::npos) return reference.substr(0, dot);
  return source ? InportUnit(reference) : OutportUnit(reference);
}

class LoopSearch {
 public:
  explicit LoopSearch(const Diagram& diagram) : feedback_(diagram.connections().size(), false) {
    const auto& connections = diagram.connections();
    for (size_t i = 0; i < connections.size(); ++i) {
      const std::string to = Unit(connections[i].to, false);
      wires_[Unit(connections[i].from, true)].push_back({i, to});
      driven_[to] = true;
    }
  }

  std::vector<bool> Run(const std::vector<std::string>& units) {
    for (const std::string& unit : units) {
      if (!driven_[unit]) Visit(unit);
    }
    for (const std::string& unit : units) Visit(unit);  // loops that no source reaches
    return std::move(feedback_);
  }

 private:
  enum class State { kNew, kOnPath, kDone };
  struct Wire {
    size_t connection;
    std::string to;
  };

  void Visit(const std::string& unit) {
    if (state_[unit] != State::kNew) return;
    state_[unit] = State::kOnPath;
    for (const Wire& wire : wires_[unit]) {
      if (state_[wire.to] == State::kOnPath) feedback_[wire.connection] = true;
      Visit(wire.to);
    }
    state_[unit] = State::kDone;
  }

  std::vector<bool> feedback_;
  std::map<std::string, std::vector<Wire>> wires_;
  std::map<std::string, bool> driven_;
  std::map<std::string, State> state_;
};

}  // namespace

std::vector<bool> FeedbackWires(const Diagram& diagram) {
  std::vector<std::string> units;
  for (const auto& port : diagram.inports()) units.push_back(InportUnit(port.name));
  for (const auto& block : diagram.blocks()) units.push_back(block.name);
  return LoopSearch(diagram).Run(units);
}

}  // namespace blocksim
