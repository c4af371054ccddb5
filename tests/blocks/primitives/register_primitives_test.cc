// The registered primitives as the loader and the CLI see them: every type present under its
// category, documented, and buildable from its defaults.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "blocks/standard_blocks.h"

namespace blocksim {
namespace {

const std::map<std::string, std::vector<std::string>> kTypesByCategory = {
    {"sources", {"Constant", "Step", "Clock", "Ramp", "Sine", "GaussianNoise"}},
    {"math",
     {"Gain", "Sum", "Product", "Integrator", "StateSpace", "TransferFunction", "Mux", "Demux"}},
    {"nonlinear", {"Saturation", "Sign"}},
    {"discrete", {"ZeroOrderHold"}}};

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
      EXPECT_EQ(type->category, category) << name;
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

TEST(PrimitiveRegistry, EveryTypeBuildsFromItsDefaults) {
  const BlockRegistry registry = Primitives();
  // StateSpace's matrices have no sensible default; 1 / (s + 1) stands in.
  const Parameters state_space = {{"A", -1.0}, {"B", 1.0}, {"C", 1.0}};
  for (const BlockType* type : registry.All()) {
    const auto block =
        registry.Make(type->name, type->name == "StateSpace" ? state_space : Parameters{});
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
