// Parts of a model that no signal joins (CompiledModel::parts) step past their own events alone
// with a fixed-step solver: each part of a diagram then runs exactly as it runs in a diagram of
// its own, and an event costs the other parts nothing but the settling at the step's end.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;
using testing::RunDiagram;

// The blocks every part may read: of time alone, so they join no parts. `kick` switches at a
// time event, so its own crossing function is at an exact zero at a step's end.
void AddSharedSources(Diagram& d) {
  AddBlock(d, "gravity", "Constant", {{"value", std::vector<double>{-9.81}}});
  AddBlock(d, "kick", "Step", {{"time", 0.7}, {"before", 0.0}, {"after", -2.0}});
}

// x' = cos(w t), held at the limits +-0.5 (for w < 2 it reaches them): four located events a
// period, at the limited integrator's own crossings.
void AddLimitedSine(Diagram& d, const std::string& name, double frequency) {
  AddBlock(d, name + "_cos", "Sine", {{"frequency", frequency}, {"phase", M_PI / 2}});
  AddBlock(d, name, "Integrator", {{"lower", -0.5}, {"upper", 0.5}});
  d.Connect(name + "_cos.y", name + ".u");
}

// A ball dropped from `height` under gravity and the kick, bouncing with restitution 0.8 (its
// velocity integrator's reset map): one located event and one state jump a bounce.
void AddBall(Diagram& d, const std::string& name, double height) {
  AddBlock(d, name + "_force", "Sum", {{"signs", std::string("++")}});
  AddBlock(d, name + "_v", "Integrator",
           {{"reset", std::string("falling")}, {"reset_value", std::string("input")}});
  AddBlock(d, name + "_rebound", "Gain", {{"k", -0.8}});
  AddBlock(d, name, "Integrator", {{"x0", height}});
  d.Connect("gravity.y", name + "_force.u1");
  d.Connect("kick.y", name + "_force.u2");
  d.Connect(name + "_force.y", name + "_v.u");
  d.Connect(name + "_v.y", name + ".u");
  d.Connect(name + ".y", name + "_v.reset");
  d.Connect(name + "_v.y", name + "_rebound.u");
  d.Connect(name + "_rebound.y", name + "_v.xr");
}

struct PartSpec {
  std::string name;
  std::function<void(Diagram&)> add;
};

std::vector<PartSpec> FourParts() {
  return {{"slow", [](Diagram& d) { AddLimitedSine(d, "slow", 1.0); }},
          {"fast", [](Diagram& d) { AddLimitedSine(d, "fast", 1.7); }},
          {"high", [](Diagram& d) { AddBall(d, "high", 10.0); }},
          {"low", [](Diagram& d) { AddBall(d, "low", 3.0); }}};
}

Diagram DiagramOf(const std::vector<PartSpec>& parts) {
  Diagram d("parts");
  AddSharedSources(d);
  for (const PartSpec& part : parts) part.add(d);
  return d;
}

SimulatorConfig Config(const std::string& solver) {
  return SimulatorConfig{.solver = solver, .stop = 6.0, .step = 1e-3, .output_step = 0.01};
}

TEST(ModelParts, IndependentLoopsArePartsAndBlocksOfTimeAloneJoinNone) {
  const CompiledModel model = CompiledModel::Compile(DiagramOf(FourParts()));
  ASSERT_EQ(model.parts().size(), 4u);
  const int gravity = model.FindBlock("gravity"), kick = model.FindBlock("kick");
  for (size_t p = 0; p < 4; ++p) {
    const CompiledModel::Scope& part = model.parts()[p];
    const std::string name = FourParts()[p].name;
    // Its own integrator's state and crossings, nobody else's.
    ASSERT_EQ(part.stateful_leaves.size(), p < 2 ? 1u : 2u) << name;
    for (int leaf : part.stateful_leaves) {
      EXPECT_EQ(model.block_name(leaf).rfind(name, 0), 0u) << model.block_name(leaf);
    }
    for (int function : part.functions) EXPECT_EQ(model.part_of_function(function), int(p));
    const bool ball = p >= 2;
    const auto evaluates = [&](int leaf) {
      return std::find(part.leaves.begin(), part.leaves.end(), leaf) != part.leaves.end();
    };
    // The balls read the shared sources; the sines read only their own.
    EXPECT_EQ(evaluates(gravity), ball) << name;
    EXPECT_EQ(evaluates(kick), ball) << name;
  }
  // The Step's switch is a function of time alone.
  EXPECT_EQ(model.part_of_function(model.slots(kick).mode_offset), -1);
}

TEST(ModelParts, OneLoopOrLoopsJoinedBySignalsAreNotSplit) {
  Diagram one("one");
  AddSharedSources(one);
  AddBall(one, "ball", 10.0);
  EXPECT_TRUE(CompiledModel::Compile(std::move(one)).parts().empty());

  Diagram joined = DiagramOf(FourParts());
  AddBlock(joined, "both", "Sum", {{"signs", std::string("++")}});
  AddBlock(joined, "watch", "Integrator");
  joined.Connect("slow.y", "both.u1");
  joined.Connect("high.y", "both.u2");
  joined.Connect("both.y", "watch.u");
  // slow and high are one part now, with the integrator that watches both.
  const CompiledModel model = CompiledModel::Compile(std::move(joined));
  EXPECT_EQ(model.parts().size(), 3u);
}

// Each part in the diagram of four gives, bit for bit, the log of its diagram alone: its events
// are located and stepped past on its own evaluations, and the others' events do not cut its
// steps. Every part has events of its own in the run.
TEST(LocalEvents, EachPartRunsExactlyAsAlone) {
  for (const std::string solver : {"rk4", "euler"}) {
    std::vector<LogRequest> logs;
    for (const PartSpec& part : FourParts()) logs.push_back({part.name + ".y", -1, part.name});
    const auto together = RunDiagram(DiagramOf(FourParts()), Config(solver), logs);
    long events_alone = 0;
    for (const PartSpec& part : FourParts()) {
      const auto alone =
          RunDiagram(DiagramOf({part}), Config(solver), {{part.name + ".y", -1, part.name}});
      EXPECT_GE(alone.stats.events, 3) << solver << " " << part.name;
      events_alone += alone.stats.events;
      ASSERT_EQ(alone.log.rows(), together.log.rows()) << solver;
      const int column = together.log.FindColumn(part.name);
      for (size_t row = 0; row < alone.log.rows(); ++row) {
        ASSERT_EQ(alone.log.value(row, 0), together.log.value(row, column))
            << solver << " " << part.name << " at t = " << alone.log.times()[row];
      }
    }
    EXPECT_EQ(together.stats.events, events_alone) << solver;
  }
}

// x' = +-1 from a relay on x with thresholds +-0.5: a triangle wave between them, whose relay
// keeps its side in a workspace, so that its part's events cut the whole model's step.
void AddRelayOscillator(Diagram& d, const std::string& name) {
  AddBlock(d, name + "_relay", "Relay",
           {{"on_point", 0.5}, {"off_point", -0.5}, {"on_value", -1.0}, {"off_value", 1.0}});
  AddBlock(d, name, "Integrator");
  d.Connect(name + ".y", name + "_relay.u");
  d.Connect(name + "_relay.y", name + ".u");
}

// Where a part may not step alone (a part with a workspace; an adaptive solver), its events cut
// the whole model, and the parts still agree with their runs alone to the solver's accuracy.
TEST(LocalEvents, WhereTheWholeModelIsCutThePartsStillAgreeWithTheirRunsAlone) {
  std::vector<PartSpec> parts = FourParts();
  parts.push_back({"relay", [](Diagram& d) { AddRelayOscillator(d, "relay"); }});
  for (const std::string solver : {"rk4", "dopri5"}) {
    SimulatorConfig config = Config(solver);
    config.rtol = 1e-10;
    config.atol = 1e-12;
    std::vector<LogRequest> logs;
    for (const PartSpec& part : parts) logs.push_back({part.name + ".y", -1, part.name});
    const auto together = RunDiagram(DiagramOf(parts), config, logs);
    for (const PartSpec& part : parts) {
      const auto alone = RunDiagram(DiagramOf({part}), config, {{part.name + ".y", -1, part.name}});
      ASSERT_EQ(alone.log.rows(), together.log.rows()) << solver;
      const int column = together.log.FindColumn(part.name);
      double worst = 0;
      for (size_t row = 0; row < alone.log.rows(); ++row) {
        worst =
            std::max(worst, std::abs(alone.log.value(row, 0) - together.log.value(row, column)));
      }
      // The whole model's cuts move a part's steps, not its accuracy: a cut rk4 step differs
      // from an uncut one by the method's error over a step, of order h^5 (measured 9e-15);
      // dopri5's, by what its tolerances allow (measured 9e-10).
      EXPECT_LT(worst, solver == "rk4" ? 1e-12 : 1e-8) << solver << " " << part.name;
    }
  }
}

// A source of time that counts its evaluations, in a part without events: x' = t - x.
class CountingClock final : public Block {
 public:
  explicit CountingClock(long* calls) : Block("CountingClock"), calls_(calls) {
    DeclareOutput("y", 1, "s", Feedthrough::None());
  }
  void CalcOutput(int, const Context& context, VectorRef y) const override {
    ++*calls_;
    y[0] = context.time();
  }

 private:
  long* calls_;
};

long QuietEvaluations(bool with_busy_part, long* busy_events) {
  long calls = 0;
  Diagram d("quiet");
  d.Add<CountingClock>("clock", &calls);
  AddBlock(d, "lag", "Sum", {{"signs", std::string("+-")}});
  AddBlock(d, "quiet", "Integrator");
  d.Connect("clock.y", "lag.u1");
  d.Connect("quiet.y", "lag.u2");
  d.Connect("lag.y", "quiet.u");
  if (with_busy_part) AddLimitedSine(d, "busy", 1.9);
  const auto result =
      RunDiagram(std::move(d),
                 SimulatorConfig{.solver = "rk4", .stop = 10.0, .step = 1e-3, .output_step = 0.01},
                 {{"quiet.y", -1, "quiet"}});
  *busy_events = result.stats.events;
  return calls;
}

// Locating an event and stepping past it takes some 30 evaluations of the part it belongs to
// (the search on the step's interpolant, the cut, the rest of the step); the other parts are
// evaluated once more, as the whole model settles at the step's end.
TEST(LocalEvents, AnEventCostsTheOtherPartsOneEvaluation) {
  long events = 0;
  const long alone = QuietEvaluations(false, &events);
  ASSERT_EQ(events, 0);
  const long together = QuietEvaluations(true, &events);
  // x' = cos(1.9 t) from 0 reaches 0.5 (sin(1.9 t) = 0.95) twice a period of 3.3 s: about 12
  // events in 10 s.
  ASSERT_GE(events, 10);
  EXPECT_LE(together - alone, events) << "events " << events;
}

}  // namespace
}  // namespace blocksim
