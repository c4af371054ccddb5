// Every compile error names the blocks and ports at fault and points at the origin that caused it.

#include <gtest/gtest.h>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

// A block with unit-carrying ports, standing for a plant, an observer or a controller: output
// `y` [rad/s] either from state alone or fed through from `u` [V].
class UnitBlock final : public Block {
 public:
  UnitBlock(bool feedthrough, std::string in_unit = "V", std::string out_unit = "rad/s")
      : Block("UnitBlock") {
    DeclareInput("u", 1, std::move(in_unit));
    DeclareOutput("y", 1, std::move(out_unit),
                  feedthrough ? Feedthrough::All() : Feedthrough::None());
    DeclareContinuousState(Eigen::VectorXd::Zero(1));
  }
  void CalcOutput(int, const Context& context, VectorRef y) const override {
    y[0] = context.continuous_state()[0];
  }
};

// Compiles `diagram` expecting a CompileError whose text holds every one of `fragments`.
void ExpectCompileError(Diagram diagram, const std::vector<std::string>& fragments) {
  try {
    CompiledModel::Compile(std::move(diagram));
    FAIL() << "expected a compile error";
  } catch (const CompileError& error) {
    for (const std::string& fragment : fragments) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
          << "missing '" << fragment << "' in: " << error.what();
    }
  }
}

TEST(CompileErrors, UnknownOutputPortListsTheBlocksOutputs) {
  Diagram d("top");
  AddBlock(d, "c", "Constant");
  AddBlock(d, "g", "Gain");
  d.Connect("c.z", "g.u", {"top.xml:7:5"});
  ExpectCompileError(std::move(d), {"top.xml:7:5: error:", "block 'c' (Constant) has no output 'z'",
                                    "its outputs: y"});
}

TEST(CompileErrors, UnknownInputPortAndUnknownBlock) {
  Diagram d("top");
  AddBlock(d, "c", "Constant");
  AddBlock(d, "g", "Gain");
  d.Connect("c.y", "g.in");
  ExpectCompileError(std::move(d), {"block 'g' (Gain) has no input 'in'", "its inputs: u"});
  Diagram e("top");
  AddBlock(e, "c", "Constant");
  e.Connect("c.y", "nowhere.u");
  ExpectCompileError(std::move(e), {"no block 'nowhere' in 'top'"});
}

TEST(CompileErrors, UnconnectedInputPointsAtItsBlock) {
  Diagram d("top");
  d.Add("g", StandardBlocks().Make("Gain", {}), {"top.xml:3:4"});
  ExpectCompileError(std::move(d), {"top.xml:3:4", "input 'g.u'", "(Gain) is not connected"});
}

TEST(CompileErrors, InputFedTwiceNamesBothSources) {
  Diagram d("top");
  AddBlock(d, "a", "Constant");
  AddBlock(d, "b", "Constant");
  AddBlock(d, "g", "Gain");
  d.Connect("a.y", "g.u", {"top.xml:10:5"});
  d.Connect("b.y", "g.u", {"top.xml:11:5"});
  ExpectCompileError(std::move(d), {"top.xml:11:5", "input 'g.u' is fed twice", "by 'a.y'",
                                    "top.xml:10:5", "by 'b.y'"});
}

TEST(CompileErrors, WidthMismatchNamesBothPortsAndWidths) {
  Diagram d("top");
  AddBlock(d, "v", "Constant", {{"value", std::vector<double>{1, 2, 3}}});
  AddBlock(d, "g", "Gain");
  d.Connect("v.y", "g.u", {"top.xml:4:2"});
  ExpectCompileError(std::move(d),
                     {"top.xml:4:2", "width mismatch", "'v.y' has width 3", "'g.u' has width 1"});
}

TEST(CompileErrors, UnitMismatchNamesBothUnits) {
  Diagram d("top");
  d.Add<UnitBlock>("plant", false, "V", "rad/s");
  d.Add<UnitBlock>("drive", false, "V", "rad/s");
  d.Connect("plant.y", "drive.u");
  d.Connect("drive.y", "plant.u");
  ExpectCompileError(std::move(d), {"unit mismatch", "is in 'rad/s'", "expects 'V'"});
}

TEST(CompileErrors, EmptyUnitMatchesAnyUnit) {
  Diagram d("top");
  d.Add<UnitBlock>("plant", false, "V", "rad/s");
  AddBlock(d, "k", "Gain");  // unitless ports
  d.Connect("plant.y", "k.u");
  d.Connect("k.y", "plant.u");
  EXPECT_NO_THROW(CompiledModel::Compile(std::move(d)));
}

TEST(CompileErrors, DuplicateBlockName) {
  Diagram d("top");
  AddBlock(d, "g", "Gain");
  try {
    d.Add("g", StandardBlocks().Make("Gain", {}), {"top.xml:9:3"});
    FAIL() << "expected an error";
  } catch (const CompileError& error) {
    EXPECT_STREQ(error.what(), "top.xml:9:3: error: duplicate block name 'g' in diagram 'top'");
  }
}

TEST(CompileErrors, AlgebraicLoopPrintsTheCyclePortByPort) {
  Diagram d("top");
  AddBlock(d, "a", "Gain");
  AddBlock(d, "b", "Gain");
  d.Connect("a.y", "b.u");
  d.Connect("b.y", "a.u");
  ExpectCompileError(std::move(d), {"algebraic loop: a.y -> b.u -> b.y -> a.u -> a.y"});
}

TEST(CompileErrors, AdrcShapedLoopIsNotAnAlgebraicLoop) {
  // plant (output from state) -> observer (output from state) -> controller (feeds through)
  // -> plant: every cycle passes an output without feedthrough, so it compiles.
  Diagram d("adrc");
  d.Add<UnitBlock>("plant", false, "", "");
  d.Add<UnitBlock>("observer", false, "", "");
  d.Add<UnitBlock>("controller", true, "", "");
  d.Connect("plant.y", "observer.u");
  d.Connect("observer.y", "controller.u");
  d.Connect("controller.y", "plant.u");
  const CompiledModel model = CompiledModel::Compile(std::move(d));
  EXPECT_EQ(model.num_blocks(), 3);
  EXPECT_EQ(model.continuous_state_size(), 3);
}

TEST(CompileErrors, PerPortFeedthroughBreaksABlockLevelFalseLoop) {
  // Mux-free version of the classic false loop: an Integrator's output never feeds through, so
  // integrator -> gain -> integrator is fine, while gain -> gain is not.
  Diagram d("ok");
  AddBlock(d, "x", "Integrator");
  AddBlock(d, "k", "Gain");
  d.Connect("x.y", "k.u");
  d.Connect("k.y", "x.u");
  EXPECT_NO_THROW(CompiledModel::Compile(std::move(d)));
}

Diagram Controller() {
  Diagram ctrl("ctrl");
  ctrl.AddInport("r");
  ctrl.AddOutport("u");
  AddBlock(ctrl, "k", "Gain", {{"k", 2.0}});
  ctrl.Connect("r", "k.u");
  ctrl.Connect("k.y", "u");
  return ctrl;
}

TEST(Subsystems, FlattenWithFullNamesAndResolveOutportAliases) {
  Diagram d("top");
  AddBlock(d, "one", "Constant", {{"value", 1.5}});
  d.AddSubsystem("ctrl", Controller());
  d.Connect("one.y", "ctrl.r");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  EXPECT_GE(model.FindBlock("ctrl/k"), 0);
  Simulator simulator(model, SimulatorConfig{.solver = "rk4", .stop = 0.1, .step = 0.1}, {});
  simulator.Run();
  EXPECT_EQ(simulator.SignalValue(model.FindSignal("ctrl.u")), 3.0);
  EXPECT_EQ(model.FindSignal("ctrl.u").name, "ctrl/k.y");
}

TEST(Subsystems, UnconnectedInportIsNamed) {
  Diagram d("top");
  d.AddSubsystem("ctrl", Controller(), {"top.xml:5:3"});
  ExpectCompileError(std::move(d), {"top.xml:5:3",
                                    "inport 'r' of subsystem 'ctrl' is not "
                                    "connected",
                                    "ctrl/k.u"});
}

TEST(Subsystems, UnknownOutportListsTheSubsystemsOutports) {
  Diagram d("top");
  AddBlock(d, "one", "Constant");
  AddBlock(d, "g", "Gain");
  d.AddSubsystem("ctrl", Controller());
  d.Connect("one.y", "ctrl.r");
  d.Connect("ctrl.v", "g.u");
  ExpectCompileError(std::move(d), {"subsystem 'ctrl' has no outport 'v'", "its outports: u"});
}

}  // namespace
}  // namespace blocksim
