#include <gtest/gtest.h>

#include <set>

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
  const std::set<std::string> adrc = {"Sond", "LinearTd", "FhanTd", "Inlsef", "Nlsef",
                                      "Leso", "Nleso",    "HanEso", "AdrcLaw"};
  const std::set<std::string> indices = {"Itae", "Iae", "Ise", "Isu"};
  EXPECT_EQ(registry.All().size(), plants.size() + adrc.size() + indices.size());
  for (const BlockType* type : registry.All()) {
    const std::set<std::string>& expected = type->category == "plants" ? plants
                                            : type->category == "adrc" ? adrc
                                                                       : indices;
    EXPECT_TRUE(expected.contains(type->name)) << type->name << " in " << type->category;
  }
}

// Every type is documented and builds from its defaults alone, with the type name it is
// registered under.
TEST(RegisterAdrcBlocks, DocumentedAndBuildableFromDefaults) {
  const BlockRegistry registry = AdrcRegistry();
  for (const BlockType* type : registry.All()) {
    EXPECT_FALSE(type->summary.empty()) << type->name;
    EXPECT_FALSE(type->equations.empty()) << type->name;
    for (const ParameterSpec& spec : type->parameters) {
      EXPECT_FALSE(spec.help.empty()) << type->name << "." << spec.name;
      EXPECT_TRUE(spec.default_value.has_value()) << type->name << "." << spec.name;
    }
    const std::unique_ptr<Block> block = registry.Make(type->name, {});
    EXPECT_EQ(block->type(), type->name);
  }
}

TEST(RegisterAdrcBlocks, ParametersReachTheBlock) {
  const BlockRegistry registry = AdrcRegistry();
  const auto eso = registry.Make("Leso", {{"order", 3.0}});
  EXPECT_EQ(eso->output_port(0).width, 4);
  EXPECT_EQ(eso->continuous_state_size(), 4);
  testing::ExpectParameterError([&] { registry.Make("Nleso", {{"order", 3.0}}); }, "c");
}

}  // namespace
}  // namespace blocksim
