// The checks of a study built in C++ (a study file's are in study_errors_test.cc): each names
// the place in words, since there is no file to point at.

#include <gtest/gtest.h>

#include <string>

#include "core/base/errors.h"
#include "core/study/study_definition.h"

namespace blocksim {
namespace {

testing::AssertionResult Refused(const StudyDefinition& study, const std::string& fragment) {
  try {
    CheckStudy(study);
  } catch (const Error& e) {
    if (!e.origin().where.empty()) return testing::AssertionFailure() << "origin " << e.what();
    if (e.message().find(fragment) == std::string::npos) {
      return testing::AssertionFailure() << "message lacks \"" << fragment << "\": " << e.what();
    }
    return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "no error";
}

StudyDefinition Sweep() {
  StudyDefinition study;
  study.name = "s";
  study.grids.push_back({GridCombine::kCross, {{"omega0", {10, 20, 35}}}});
  return study;
}

TEST(StudyCheckTest, AValidStudyPasses) {
  EXPECT_NO_THROW(CheckStudy(Sweep()));
  EXPECT_EQ(FindStudyProblem(Sweep()), std::nullopt);
}

TEST(StudyCheckTest, ProblemsNameTheirPlaceAndField) {
  StudyDefinition study = Sweep();
  study.grids.push_back({GridCombine::kZip, {{"a", {1, 2}}, {"b", {1, 2, 3}}}});
  EXPECT_TRUE(Refused(study,
                      "study 's', grid 2 parameter 'b' has 3 values, but 'a', the first "
                      "parameter of its zipped grid, has 2"));
  const std::optional<StudyProblem> problem = FindStudyProblem(study);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->place.section, StudySection::kGrid);
  EXPECT_EQ(problem->place.grid, 1);
  EXPECT_EQ(problem->place.parameter, 1);
  EXPECT_EQ(problem->problem.field, "");
}

TEST(StudyCheckTest, EveryKindOfProblem) {
  StudyDefinition empty_grid = Sweep();
  empty_grid.grids.push_back({});
  EXPECT_TRUE(Refused(empty_grid, "grid 2 has no parameters"));

  StudyDefinition no_values = Sweep();
  no_values.grids[0].parameters[0].values.clear();
  EXPECT_TRUE(Refused(no_values, "grid 1 parameter 'omega0' (values) lists no values"));

  StudyDefinition bad_name = Sweep();
  bad_name.grids[0].parameters[0].name = "nleso..omega0";
  EXPECT_TRUE(Refused(bad_name, "(name) must name a diagram parameter"));

  StudyDefinition bad_count = Sweep();
  bad_count.samples = Samples{0, SampleMethod::kRandom, {{"J", NormalDistribution{}}}};
  EXPECT_TRUE(Refused(bad_count, "samples (count) must be at least 1, got 0"));

  StudyDefinition bad_distribution = Sweep();
  bad_distribution.samples =
      Samples{5, SampleMethod::kRandom, {{"J", NormalDistribution{0.2752, -0.02, {}}}}};
  EXPECT_TRUE(Refused(bad_distribution,
                      "samples parameter 'J' (normal) needs a positive standard deviation"));

  StudyDefinition twice = Sweep();
  twice.samples = Samples{5, SampleMethod::kRandom, {{"omega0", UniformDistribution{10, 20}}}};
  EXPECT_TRUE(Refused(twice,
                      "samples parameter 'omega0' is varied twice (first as grid 1 "
                      "parameter 'omega0')"));

  StudyDefinition seeded_and_varied = Sweep();
  seeded_and_varied.seeds = Seeds{4, {"omega0"}};
  EXPECT_TRUE(
      Refused(seeded_and_varied, "seeds parameter 'omega0' is a seed parameter and also varied"));

  StudyDefinition seeded_twice;
  seeded_twice.seeds = Seeds{4, {"noise_seed", "noise_seed"}};
  EXPECT_TRUE(Refused(seeded_twice, "is seeded twice"));

  StudyDefinition keep = Sweep();
  keep.keep = {{"y", "y"}, 1};
  EXPECT_TRUE(Refused(keep, "keep (signals) lists signal 'y' twice"));
  keep.keep = {{"y"}, 0};
  EXPECT_TRUE(Refused(keep, "keep (decimate) must be at least 1, got 0"));

  EXPECT_TRUE(Refused(StudyDefinition{}, "varies nothing"));
}

TEST(StudyCheckTest, TooManyRunsAreRefusedWithTheirCount) {
  StudyDefinition study = Sweep();
  study.samples = Samples{200000, SampleMethod::kRandom, {{"J", UniformDistribution{0, 1}}}};
  study.seeds = Seeds{2, {}};
  EXPECT_TRUE(Refused(study,
                      "has 1200000 runs (3 grid points x 200000 samples x 2 replicates), "
                      "more than the limit of 1000000"));
  study.samples->count = 1000000 / 6;  // 166666 x 6 = 999996
  EXPECT_NO_THROW(CheckStudy(study));
  // A grid too big to count: the product would overflow without saturation.
  StudyDefinition huge;
  for (const char* name : {"a", "b", "c", "d", "e"}) {
    huge.grids.push_back({GridCombine::kCross, {{name, std::vector<double>(10000, 1.0)}}});
  }
  EXPECT_TRUE(Refused(huge, "has over 1000000 runs (over 1000000 grid points"));
}

}  // namespace
}  // namespace blocksim
