#include "apps/name_groups.h"

#include <gtest/gtest.h>

namespace blocksim {
namespace {

using Names = std::vector<std::string>;

TEST(NameGroupsTest, TheControllerWordMakesTheLinesOfAnIndex) {
  // Figure 4's indices: itae_nleso fits both "*_nleso" and "itae_*"; the later word wins.
  const std::vector<NameGroup> groups =
      GroupNames({"itae_nleso", "itae_leso", "isu_nleso", "isu_leso", "isu_unlimited_nleso",
                  "isu_unlimited_leso"});
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].pattern, "itae_*");
  EXPECT_EQ(groups[0].names, (Names{"itae_nleso", "itae_leso"}));
  EXPECT_EQ(groups[0].labels, (Names{"nleso", "leso"}));
  EXPECT_EQ(groups[1].pattern, "isu_*");
  EXPECT_EQ(groups[1].labels, (Names{"nleso", "leso"}));
  EXPECT_EQ(groups[2].pattern, "isu_unlimited_*");
  EXPECT_EQ(groups[2].names, (Names{"isu_unlimited_nleso", "isu_unlimited_leso"}));
  EXPECT_EQ(groups[2].Words(" "), "isu unlimited");
}

TEST(NameGroupsTest, AControllerInTheMiddleOfTheName) {
  // Figure 6's indices, in the order the diagram declares them.
  const std::vector<NameGroup> groups =
      GroupNames({"itae_nleso", "itae_nleso_perturbed", "itae_leso", "itae_leso_perturbed",
                  "isu_nleso_perturbed", "isu_leso_perturbed"});
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].pattern, "itae_*");
  EXPECT_EQ(groups[0].names, (Names{"itae_nleso", "itae_leso"}));
  EXPECT_EQ(groups[1].pattern, "itae_*_perturbed");
  EXPECT_EQ(groups[1].names, (Names{"itae_nleso_perturbed", "itae_leso_perturbed"}));
  EXPECT_EQ(groups[1].labels, (Names{"nleso", "leso"}));
  EXPECT_EQ(groups[1].Words("_"), "itae_perturbed");
  EXPECT_EQ(groups[2].pattern, "isu_*_perturbed");
}

TEST(NameGroupsTest, SignalsGroupLikeIndices) {
  const std::vector<NameGroup> groups = GroupNames({"y_nleso", "y_leso"});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].Words("_"), "y");
  EXPECT_EQ(groups[0].labels, (Names{"nleso", "leso"}));
}

TEST(NameGroupsTest, ANameWithoutPartnerStandsAlone) {
  const std::vector<NameGroup> groups = GroupNames({"speed", "a_b", "ripple_max", "itae_x"});
  ASSERT_EQ(groups.size(), 4u);
  for (size_t i = 0; i < groups.size(); ++i) {
    EXPECT_EQ(groups[i].pattern, groups[i].names[0]);
    EXPECT_EQ(groups[i].labels, groups[i].names);
    EXPECT_EQ(groups[i].Words("_"), groups[i].names[0]);
  }
}

TEST(NameGroupsTest, ANameWhosePartnersChoseAnotherPatternStandsAlone) {
  // isu_nleso fits "*_nleso" with itae_nleso, but itae_nleso goes with itae_leso.
  const std::vector<NameGroup> groups = GroupNames({"itae_nleso", "itae_leso", "isu_nleso"});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].pattern, "itae_*");
  EXPECT_EQ(groups[1].pattern, "isu_nleso");
  EXPECT_EQ(groups[1].labels, (Names{"isu_nleso"}));
}

TEST(NameGroupsTest, NoNamesNoGroups) { EXPECT_TRUE(GroupNames({}).empty()); }

}  // namespace
}  // namespace blocksim
