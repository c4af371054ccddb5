#include "core/loader/seed.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "tests/loader/loader_test_util.h"
#include "tests/loader/test_blocks.h"

namespace blocksim::loader_test {
namespace {

TEST(SeedTest, Fnv1aMatchesPublishedTestVectors) {
  // From the FNV reference test suite (Fowler, Noll, Vo).
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(SeedTest, BlockSeedHashesTheRunSeedBytesThenTheName) {
  // The whole 64-bit hash, which a seed parameter holds exactly.
  const std::string bytes = std::string("\x2a\x01\0\0\0\0\0\0", 8) + "plant/noise.seed";
  EXPECT_EQ(DeriveBlockSeed(0x12a, "plant/noise.seed"), Fnv1a64(bytes));
}

std::uint64_t SeedOf(const LoadedDiagram& loaded, const std::string& full_name) {
  for (const BlockInstance& instance : loaded.blocks) {
    if (instance.full_name == full_name) return instance.parameters.GetSeed("seed");
  }
  throw std::runtime_error("no block " + full_name);
}

class DiagramSeedTest : public testing::Test {
 protected:
  std::string Write(const std::string& simulation) {
    files_.Write("m.xml", R"(<model><blocks>
  <block name="n" type="Noise"/>
</blocks></model>)");
    return files_.Write("d.xml", "<diagram>" + simulation + R"(<blocks>
  <block name="n1" type="Noise"/>
  <block name="n2" type="Noise"/>
  <block name="fixed" type="Noise" seed="5"/>
  <block name="m" type="model" src="m.xml"/>
</blocks></diagram>)");
  }

  test_support::ScratchDir files_;
};

TEST_F(DiagramSeedTest, UnsetSeedsComeFromTheRunSeedAndTheFullName) {
  const LoadedFile file = Load(Write("<simulation seed=\"7\"/>"));
  const LoadedDiagram& loaded = file.loaded;
  EXPECT_EQ(loaded.seed, 7u);
  // Each seed parameter is named by its block's full name and its own name.
  EXPECT_EQ(SeedOf(loaded, "n1"), DeriveBlockSeed(7, "n1.seed"));
  EXPECT_EQ(SeedOf(loaded, "m/n"), DeriveBlockSeed(7, "m/n.seed"));
  EXPECT_NE(SeedOf(loaded, "n1"), SeedOf(loaded, "n2"));
  EXPECT_EQ(SeedOf(loaded, "fixed"), 5u);  // a seed the diagram sets is kept
  // The block itself receives the seed.
  for (const Diagram::BlockEntry& entry : file.diagram.blocks()) {
    if (entry.name == "n2") {
      EXPECT_EQ(dynamic_cast<const TestNoise&>(*entry.block).seed(), SeedOf(loaded, "n2"));
    }
  }
}

TEST_F(DiagramSeedTest, SameRunSeedSameSeeds) {
  const std::string path = Write("<simulation seed=\"7\"/>");
  const LoadedDiagram first = Load(path).loaded;
  const LoadedDiagram second = Load(path).loaded;
  for (const std::string name : {"n1", "n2", "m/n"}) {
    EXPECT_EQ(SeedOf(first, name), SeedOf(second, name));
  }
}

TEST_F(DiagramSeedTest, OptionSeedOverridesTheDiagramsAndChangesTheBlocks) {
  const std::string path = Write("<simulation seed=\"7\"/>");
  LoadOptions options;
  options.seed = 8;
  const LoadedDiagram loaded = Load(path, options).loaded;
  EXPECT_EQ(loaded.seed, 8u);
  EXPECT_EQ(SeedOf(loaded, "n1"), DeriveBlockSeed(8, "n1.seed"));
  EXPECT_NE(SeedOf(loaded, "n1"), SeedOf(Load(path).loaded, "n1"));
}

TEST_F(DiagramSeedTest, RunSeedDefaultsToOne) {
  const LoadedDiagram loaded = Load(Write("")).loaded;
  EXPECT_EQ(loaded.seed, 1u);
  EXPECT_EQ(SeedOf(loaded, "n1"), DeriveBlockSeed(1, "n1.seed"));
}

TEST_F(DiagramSeedTest, SeedsAreExactOverTheWholeRange) {
  // 2^64 - 1 and 2^53 + 1 are no doubles; a seed written in the diagram reaches the block as the
  // 64-bit word it is.
  const LoadedFile file = Load(files_.Write("d.xml", R"(<diagram><blocks>
  <block name="top" type="Noise" seed="18446744073709551615"/>
  <block name="odd" type="Noise" seed="9007199254740993"/>
</blocks></diagram>)"));
  const LoadedDiagram& loaded = file.loaded;
  EXPECT_EQ(SeedOf(loaded, "top"), 18446744073709551615ull);
  EXPECT_EQ(SeedOf(loaded, "odd"), 9007199254740993ull);
  for (const Diagram::BlockEntry& entry : file.diagram.blocks()) {
    EXPECT_EQ(dynamic_cast<const TestNoise&>(*entry.block).seed(), SeedOf(loaded, entry.name));
  }
}

}  // namespace
}  // namespace blocksim::loader_test
