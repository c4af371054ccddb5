// Every registered block type against its own declarations: built from its example, each is
// evaluated by the checked harness (core/block_harness.h), which sets every input an output
// does not declare as feedthrough to NaN and requires finite results, so a block that reads an
// undeclared input or leaves a result unwritten fails here whatever its type.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::Vec;

// Finite, non-zero and distinct from port to port and element to element (a divisor of 0 or
// equal inputs would hide nothing, but could make a correct block's result infinite).
Eigen::VectorXd TestValues(int port, int width) {
  Eigen::VectorXd values(width);
  for (int k = 0; k < width; ++k)
    values[k] = (port % 2 == 0 ? 1 : -1) * (0.75 + 0.5 * port + 0.125 * k);
  return values;
}

// Checked evaluation of everything `block` computes, at t = 0.3 with finite inputs and the
// modes the engine would set there.
void EvaluateChecked(const Block& block) {
  BlockHarness h(block);
  h.SetChecked(true).SetTime(0.3);
  for (int port = 0; port < block.num_inputs(); ++port) {
    h.SetInput(port, TestValues(port, block.input_port(port).width));
  }
  h.SetModesFromZeroCrossings();
  for (int port = 0; port < block.num_outputs(); ++port) h.Output(port);
  h.Derivatives();
  h.DiscreteUpdate();
  h.ZeroCrossings();
}

TEST(AllBlocks, KeepTheirDeclarationsUnderCheckedEvaluation) {
  const BlockRegistry& registry = StandardBlocks();
  size_t visited = 0;
  for (const BlockType* type : registry.All()) {
    SCOPED_TRACE(type->name);
    try {
      EvaluateChecked(*registry.Make(type->name, type->example));
    } catch (const Error& e) {
      ADD_FAILURE() << type->name << " does not build from its example: " << e.message();
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
    ++visited;
  }
  EXPECT_GT(visited, 0u);
  EXPECT_EQ(visited, registry.All().size());
}

// Without one of its required parameters a type does not build, and the error names both the
// parameter and the type.
TEST(AllBlocks, RequiredParametersAreRequired) {
  const BlockRegistry& registry = StandardBlocks();
  for (const BlockType* type : registry.All()) {
    for (const ParameterSpec& spec : type->parameters) {
      if (spec.default_value) continue;
      Parameters without;
      for (const auto& [name, value] : type->example.entries()) {
        if (name != spec.name) without.Set(name, value);
      }
      try {
        registry.Make(type->name, without);
        ADD_FAILURE() << type->name << " builds without '" << spec.name << "'";
      } catch (const ParameterError& e) {
        EXPECT_EQ(e.parameter(), spec.name) << e.message();
        EXPECT_NE(e.message().find(type->name), std::string::npos) << e.message();
      }
    }
  }
}

// No integer parameter (a width, an order, a count) takes a size that would allocate gigabytes
// before the run could start: 1e8 is refused, and the error names the parameter and the type.
TEST(AllBlocks, SizesAreBounded) {
  const BlockRegistry& registry = StandardBlocks();
  int integers = 0;
  for (const BlockType* type : registry.All()) {
    for (const ParameterSpec& spec : type->parameters) {
      if (spec.kind != ParameterKind::kInteger) continue;
      ++integers;
      Parameters huge = type->example;
      huge.Set(spec.name, 1e8);
      try {
        registry.Make(type->name, huge);
        ADD_FAILURE() << type->name << " builds with " << spec.name << " = 1e8";
      } catch (const ParameterError& e) {
        EXPECT_EQ(e.parameter(), spec.name) << e.message();
        EXPECT_NE(e.message().find(type->name), std::string::npos) << e.message();
      }
    }
  }
  EXPECT_GT(integers, 5);  // the widths of the primitives and the orders of the ADRC blocks
}

// Declares y from the state only, yet reads u.
class ReadsUndeclaredInput final : public Block {
 public:
  ReadsUndeclaredInput() : Block("ReadsUndeclaredInput"), u_(DeclareInput("u")) {
    DeclareOutput("y", 1, "", Feedthrough::None());
  }
  void CalcOutput(int, const Context& context, VectorRef output) const override {
    output[0] = context.input_value(u_);
  }

 private:
  int u_;
};

// Writes only the first of its two outputs' elements and the first of its two derivatives.
class LeavesResultsUnwritten final : public Block {
 public:
  LeavesResultsUnwritten() : Block("LeavesResultsUnwritten") {
    DeclareOutput("y", 2, "", Feedthrough::None());
    DeclareContinuousState(Eigen::VectorXd::Zero(2));
  }
  void CalcOutput(int, const Context&, VectorRef output) const override { output[0] = 1; }
  void CalcDerivatives(const Context&, VectorRef derivatives) const override { derivatives[0] = 1; }
};

// The message names the block, the output and the input it must not read.
TEST(CheckedHarness, CatchesAnOutputThatReadsAnUndeclaredInput) {
  const ReadsUndeclaredInput block;
  EXPECT_EQ(BlockHarness(block).SetInput("u", 2.0).OutputValue("y"), 2);  // unchecked: unnoticed
  try {
    BlockHarness(block).SetChecked(true).SetInput("u", 2.0).Output("y");
    ADD_FAILURE() << "the checked harness accepted an output that reads an undeclared input";
  } catch (const std::logic_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("ReadsUndeclaredInput"), std::string::npos) << message;
    EXPECT_NE(message.find("output 'y'"), std::string::npos) << message;
    EXPECT_NE(message.find("'u'"), std::string::npos) << message;
  }
}

TEST(CheckedHarness, CatchesUnwrittenResults) {
  const LeavesResultsUnwritten block;
  BlockHarness h(block);
  h.SetChecked(true);
  EXPECT_THROW(h.Output("y"), std::logic_error);
  EXPECT_THROW(h.Derivatives(), std::logic_error);
  h.SetChecked(false);  // unchecked, the unwritten elements read as 0
  testing::ExpectVectorNear(h.Output("y"), Vec({1, 0}));
  testing::ExpectVectorNear(h.Derivatives(), Vec({1, 0}));
}

// A NaN the test itself sets could not be told from one the block makes.
TEST(CheckedHarness, NeedsFiniteInputs) {
  const ReadsUndeclaredInput block;
  BlockHarness h(block);
  h.SetChecked(true).SetInput("u", NAN);
  EXPECT_THROW(h.Derivatives(), std::invalid_argument);
}

}  // namespace
}  // namespace blocksim
