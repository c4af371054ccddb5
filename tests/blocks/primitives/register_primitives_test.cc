// The registered primitives as the loader and the CLI see them: every type present under its
// category, documented, and buildable from its defaults and example values.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "blocks/standard_blocks.h"

namespace blocksim {
namespace {

// One entry per group of registrations, so that a category may appear more than once.
const std::vector<std::pair<BlockCategory, std::vector<std::string>>> kTypesByCategory = {
    {BlockCategory::kSources, {"Constant", "Step", "Clock", "Ramp", "Sine", "GaussianNoise"}},
    {BlockCategory::kMath,
     {"Gain", "Sum", "Product", "Integrator", "StateSpace", "TransferFunction", "Mux", "Demux",
      "Pid"}},
    {BlockCategory::kNonlinear, {"Saturation", "Sign"}},
    {BlockCategory::kDiscrete,
     {"ZeroOrderHold", "UnitDelay", "DiscreteIntegrator", "DiscreteStateSpace",
      "DiscreteTransferFunction", "DiscreteFilter", "DiscretePid"}},
    {BlockCategory::kSources, {"Pulse", "Chirp", "UniformNoise", "Signal", "FromFile"}},
    {BlockCategory::kMath, {"Fcn", "Math", "Abs", "MinMax", "TransportDelay"}},
    {BlockCategory::kNonlinear,
     {"Switch", "Relay", "DeadZone", "RateLimiter", "Backlash", "Quantizer", "Compare",
      "LogicalOperator"}},
    {BlockCategory::kTables, {"Lookup1D", "Lookup2D"}}};

BlockRegistry Primitives() {
  BlockRegistry registry;
  RegisterPrimitiveBlocks(registry);
  return registry;
}

TEST(PrimitiveRegistry, EveryPrimitiveUnderItsCategory) {
  const BlockRegistry registry = Primitives();
  size_t count = 0;
  for (const auto& [category, names] : kTypesByCategory) {
    for (const std::string& name : names) {
      const BlockType* type = registry.Find(name);
      ASSERT_NE(type, nullptr) << name;
      EXPECT_EQ(ToString(type->category), ToString(category)) << name;
      ++count;
    }
  }
  EXPECT_EQ(registry.All().size(), count);
}

TEST(PrimitiveRegistry, EveryTypeAndParameterIsDocumented) {
  const BlockRegistry registry = Primitives();
  for (const BlockType* type : registry.All()) {
    EXPECT_FALSE(type->summary.empty()) << type->name;
    EXPECT_FALSE(type->equations.empty()) << type->name;
    std::set<std::string> names;
    for (const ParameterSpec& spec : type->parameters) {
      EXPECT_FALSE(spec.help.empty()) << type->name << "." << spec.name;
      EXPECT_TRUE(names.insert(spec.name).second) << type->name << "." << spec.name << " twice";
    }
  }
}

TEST(PrimitiveRegistry, EveryTypeBuildsFromItsDefaultsAndExample) {
  const BlockRegistry registry = Primitives();
  for (const BlockType* type : registry.All()) {
    // The example gives every parameter without a default (StateSpace's matrices).
    for (const ParameterSpec& spec : type->parameters) {
      EXPECT_TRUE(spec.default_value || type->example.Has(spec.name))
          << type->name << "." << spec.name;
    }
    const auto block = registry.Make(type->name, type->example);
    EXPECT_EQ(block->type(), type->name);
  }
}

TEST(PrimitiveRegistry, MakeRejectsAParameterOutOfRangeNamingIt) {
  try {
    Primitives().Make("Saturation", {{"lower", 5.0}, {"upper", 1.0}});
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "lower");
    EXPECT_EQ(e.message(),
              "parameter 'lower' of Saturation must be below upper, got lower = 5 and upper = 1");
  }
}

}  // namespace
}  // namespace blocksim
