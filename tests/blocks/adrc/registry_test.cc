#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "blocks/standard_blocks.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

BlockRegistry AdrcRegistry() {
  BlockRegistry registry;
  RegisterAdrcBlocks(registry);
  return registry;
}

TEST(RegisterAdrcBlocks, EveryTypeWithItsCategory) {
  const BlockRegistry registry = AdrcRegistry();
  const std::set<std::string> plants = {"PmdcMotor", "PmdcMotorBrunovsky"};
  const std::set<std::string> adrc = {"Sond",    "LinearTd",     "FhanTd",       "Inlsef",
                                      "Nlsef",   "Leso",         "Nleso",        "HanEso",
                                      "AdrcLaw", "DiscreteSond", "DiscreteLeso", "DiscreteNleso"};
  const std::set<std::string> indices = {"Itae", "Iae", "Ise", "Isu"};
  EXPECT_EQ(registry.All().size(), plants.size() + adrc.size() + indices.size());
  for (const BlockType* type : registry.All()) {
    const std::set<std::string>& expected = type->category == BlockCategory::kPlants ? plants
                                            : type->category == BlockCategory::kAdrc ? adrc
                                                                                     : indices;
    EXPECT_TRUE(expected.contains(type->name)) << type->name << " in " << ToString(type->category);
  }
}

// Every type is documented and builds from its example, with the type name it is registered
// under. The library holds no plant: the paper's numbers are the models' (models/*.xml), so
// every parameter of a plant, observer gain or feedback gain is required.
TEST(RegisterAdrcBlocks, DocumentedAndBuildableFromTheExample) {
  const BlockRegistry registry = AdrcRegistry();
  for (const BlockType* type : registry.All()) {
    EXPECT_FALSE(type->summary.empty()) << type->name;
    EXPECT_FALSE(type->equations.empty()) << type->name;
    for (const ParameterSpec& spec : type->parameters) {
      EXPECT_FALSE(spec.help.empty()) << type->name << "." << spec.name;
      if (!spec.default_value) {
        EXPECT_TRUE(type->example.Has(spec.name)) << type->name << "." << spec.name;
      }
    }
    const std::unique_ptr<Block> block = registry.Make(type->name, type->example);
    EXPECT_EQ(block->type(), type->name);
  }
}

// The parameters with no neutral value, type by type.
TEST(RegisterAdrcBlocks, RequiredParameters) {
  const std::map<std::string, std::set<std::string>> required = {
      {"PmdcMotor", {"R", "L", "Kb", "Kt", "J", "b", "N", "Fc", "b0"}},
      {"PmdcMotorBrunovsky", {"R", "L", "Kb", "Kt", "J", "b", "N"}},
      {"Sond", {"a", "b", "c", "sigma"}},
      {"LinearTd", {"sigma", "zeta"}},
      {"FhanTd", {"r0", "h0"}},
      {"Inlsef", {"k11", "k12", "k21", "k22", "mu1", "mu2", "alpha1", "alpha2"}},
      {"Nlsef", {"beta1", "beta2", "alpha1", "alpha2", "delta"}},
      {"Leso", {"b0"}},
      {"Nleso", {"b0", "c", "K_alpha", "alpha"}},
      {"HanEso", {"b0", "delta"}},
      {"AdrcLaw", {"b0"}},
      {"Itae", {}},
      {"Iae", {}},
      {"Ise", {}},
      {"Isu", {}},
      {"DiscreteSond", {"a", "b", "c", "sigma"}},
      {"DiscreteLeso", {"b0"}},
      {"DiscreteNleso", {"b0", "c", "K_alpha", "alpha"}}};
  const BlockRegistry registry = AdrcRegistry();
  for (const BlockType* type : registry.All()) {
    std::set<std::string> names;
    for (const ParameterSpec& spec : type->parameters) {
      if (!spec.default_value) names.insert(spec.name);
    }
    EXPECT_EQ(names, required.at(type->name)) << type->name;
  }
}

TEST(RegisterAdrcBlocks, ParametersReachTheBlock) {
  const BlockRegistry registry = AdrcRegistry();
  const auto eso = registry.Make("Leso", testing::ExampleWith("Leso", "order", 3.0));
  EXPECT_EQ(eso->output_port(0).width, 4);
  EXPECT_EQ(eso->continuous_state_size(), 4);
  testing::ExpectParameterError(
      [&] { registry.Make("Nleso", testing::ExampleWith("Nleso", "order", 3.0)); }, "c");
}

}  // namespace
}  // namespace blocksim
