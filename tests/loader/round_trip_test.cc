// tests/loader/data/diagrams/cascade_step.xml, written by hand, against the same diagram built
// in C++: the same tree of blocks, parameters and connections, the same compiled model, and the
// same simulated signals to the last bit (which also match the analytic solution).

#include <gtest/gtest.h>

#include <cmath>

#include "core/compiled_model.h"
#include "core/loader/seed.h"
#include "core/simulator.h"
#include "tests/loader/loader_test_util.h"
#include "tests/loader/test_blocks.h"

namespace blocksim::loader_test {
namespace {

constexpr double kTau = 0.5;

Diagram FirstOrder(double tau, double k) {
  Diagram lag("first_order");
  lag.AddInport("r");
  lag.AddOutport("y");
  lag.Add<TestGain>("in", TestGainSettings{.k = k / tau});
  lag.Add<TestGain>("fb", TestGainSettings{.k = 1 / tau});
  lag.Add<TestSum>("err", TestSumSettings{.signs = "+-"});
  lag.Add<TestIntegrator>("x", TestIntegratorSettings{});
  lag.Connect("r", "in.u");
  lag.Connect("in.y", "err.u1");
  lag.Connect("x.y", "fb.u");
  lag.Connect("fb.y", "err.u2");
  lag.Connect("err.y", "x.u");
  lag.Connect("x.y", "y");
  return lag;
}

Diagram CascadeStep() {
  Diagram cascade("cascade");
  cascade.AddInport("r");
  cascade.AddOutport("y");
  cascade.AddSubsystem("stage1", FirstOrder(kTau, 1));
  cascade.AddSubsystem("stage2", FirstOrder(kTau / 2, 2));
  cascade.Connect("r", "stage1.r");
  cascade.Connect("stage1.y", "stage2.r");
  cascade.Connect("stage2.y", "y");

  Diagram top("cascade_step");
  top.Add<TestNoise>("src", TestNoiseSettings{.mean = 1, .seed = DeriveBlockSeed(42, "src.seed")});
  top.AddSubsystem("plant", std::move(cascade));
  top.Add<TestPolynomial>("shape", TestPolynomialSettings{.c = {0, 1, -0.5}});
  top.Add<TestRepeat>("fan", TestRepeatSettings{.n = 3});
  top.Connect("src.y", "plant.r");
  top.Connect("plant.y", "shape.u");
  top.Connect("shape.y", "fan.u");
  return top;
}

// Leaves compare by type and by the parameters each test block exposes.
void ExpectSameLeaf(const Block& loaded, const Block& built, const std::string& name) {
  ASSERT_EQ(loaded.type(), built.type()) << name;
  if (const auto* gain = dynamic_cast<const TestGain*>(&loaded)) {
    EXPECT_EQ(gain->k(), dynamic_cast<const TestGain&>(built).k()) << name;
  }
  if (const auto* polynomial = dynamic_cast<const TestPolynomial*>(&loaded)) {
    EXPECT_EQ(polynomial->c(), dynamic_cast<const TestPolynomial&>(built).c()) << name;
  }
  if (const auto* noise = dynamic_cast<const TestNoise*>(&loaded)) {
    EXPECT_EQ(noise->seed(), dynamic_cast<const TestNoise&>(built).seed()) << name;
  }
  EXPECT_EQ(loaded.num_inputs(), built.num_inputs()) << name;
  for (int i = 0; i < loaded.num_outputs(); ++i) {
    EXPECT_EQ(loaded.output_port(i).width, built.output_port(i).width) << name;
  }
  EXPECT_EQ(loaded.continuous_initial_state(), built.continuous_initial_state()) << name;
}

void ExpectSameTree(const Diagram& loaded, const Diagram& built) {
  EXPECT_EQ(loaded.name(), built.name());
  auto names = [](const std::vector<Diagram::Boundary>& ports) {
    std::vector<std::string> result;
    for (const auto& port : ports) result.push_back(port.name);
    return result;
  };
  EXPECT_EQ(names(loaded.inports()), names(built.inports()));
  EXPECT_EQ(names(loaded.outports()), names(built.outports()));
  ASSERT_EQ(loaded.blocks().size(), built.blocks().size()) << loaded.name();
  for (size_t i = 0; i < loaded.blocks().size(); ++i) {
    const Diagram::BlockEntry& a = loaded.blocks()[i];
    const Diagram::BlockEntry& b = built.blocks()[i];
    ASSERT_EQ(a.name, b.name);
    ASSERT_EQ(a.subsystem != nullptr, b.subsystem != nullptr) << a.name;
    if (a.subsystem) {
      ExpectSameTree(*a.subsystem, *b.subsystem);
    } else {
      ExpectSameLeaf(*a.block, *b.block, a.name);
    }
  }
  ASSERT_EQ(loaded.connections().size(), built.connections().size()) << loaded.name();
  for (size_t i = 0; i < loaded.connections().size(); ++i) {
    EXPECT_EQ(loaded.connections()[i].from, built.connections()[i].from);
    EXPECT_EQ(loaded.connections()[i].to, built.connections()[i].to);
  }
}

std::string DataDiagram() {
  return test_support::SourceDir() + "/tests/loader/data/diagrams/cascade_step.xml";
}

TEST(RoundTripTest, SameDiagramTree) { ExpectSameTree(Load(DataDiagram()).diagram, CascadeStep()); }

TEST(RoundTripTest, SameCompiledModel) {
  LoadedFile file = Load(DataDiagram());
  const CompiledModel from_file = CompileLoaded(std::move(file.diagram), file.loaded);
  const CompiledModel from_code = CompiledModel::Compile(CascadeStep());
  ASSERT_EQ(from_file.num_blocks(), from_code.num_blocks());
  for (int i = 0; i < from_file.num_blocks(); ++i) {
    EXPECT_EQ(from_file.block_name(i), from_code.block_name(i));
    EXPECT_EQ(from_file.block(i).type(), from_code.block(i).type());
  }
  EXPECT_EQ(from_file.continuous_initial_state(), from_code.continuous_initial_state());
  for (const std::string signal : {"plant.y", "plant/stage2/x.y", "fan.y"}) {
    EXPECT_EQ(from_file.FindSignal(signal).offset, from_code.FindSignal(signal).offset);
    EXPECT_EQ(from_file.FindSignal(signal).width, from_code.FindSignal(signal).width);
  }
}

TEST(RoundTripTest, SameSimulatedSignals) {
  LoadedFile file = Load(DataDiagram());
  const LoadedDiagram& loaded = file.loaded;
  CompiledModel from_file = CompileLoaded(std::move(file.diagram), loaded);
  CompiledModel from_code = CompiledModel::Compile(CascadeStep());
  Simulator file_run(from_file, loaded.config, loaded.logs);
  Simulator code_run(from_code, loaded.config, loaded.logs);
  file_run.Run();
  code_run.Run();
  const SignalLog& a = file_run.log();
  const SignalLog& b = code_run.log();
  ASSERT_EQ(a.names(), b.names());
  EXPECT_EQ(a.times(), b.times());
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_GT(a.rows(), 100u);  // 2 s on a 0.01 s grid
  for (size_t column = 0; column < a.columns(); ++column) {
    EXPECT_EQ(a.Column(column), b.Column(column)) << a.names()[column];
  }
  // Two lags in series, tau1 = 0.5 and tau2 = 0.25 with gain 2, from rest, input 1:
  //   y1 = 1 - exp(-t/tau1),  y = 2 (1 - (tau1 exp(-t/tau1) - tau2 exp(-t/tau2)) / (tau1 - tau2)).
  const int y = a.FindColumn("y");
  const int y1 = a.FindColumn("y1");
  const int shaped = a.FindColumn("shaped");
  ASSERT_GE(y, 0);
  ASSERT_GE(y1, 0);
  ASSERT_GE(shaped, 0);
  const double tau1 = kTau;
  const double tau2 = kTau / 2;
  for (size_t row = 0; row < a.rows(); ++row) {
    const double t = a.times()[row];
    const double expected =
        2 * (1 - (tau1 * std::exp(-t / tau1) - tau2 * std::exp(-t / tau2)) / (tau1 - tau2));
    EXPECT_NEAR(a.value(row, y1), 1 - std::exp(-t / tau1), 1e-9) << t;
    EXPECT_NEAR(a.value(row, y), expected, 1e-9) << t;
    EXPECT_NEAR(a.value(row, shaped), expected - 0.5 * expected * expected, 1e-9) << t;
  }
}

}  // namespace
}  // namespace blocksim::loader_test
