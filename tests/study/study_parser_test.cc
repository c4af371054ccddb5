// Parsing every construct of the study format into the StudyDefinition and the origins.

#include "core/loader/study_parser.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/loader/xml_source.h"
#include "core/study/study_runs.h"
#include "tests/study/study_file_util.h"

namespace blocksim::study_test {
namespace {

TEST(StudyParserTest, EveryConstruct) {
  const std::string path = test_support::SourceDir() + "/tests/study/data/all_constructs.xml";
  const StudySpec spec = ParseStudy(XmlSource::Read(path));
  const StudyDefinition& study = spec.definition;
  EXPECT_EQ(study.name, "all_constructs");
  EXPECT_EQ(study.diagram,
            (std::filesystem::path(test_support::SourceDir()) / "diagrams/paper/fig5_noise.xml")
                .lexically_normal()
                .string());
  EXPECT_EQ(study.seed, 42u);

  ASSERT_EQ(study.grids.size(), 2u);
  EXPECT_EQ(study.grids[0].combine, GridCombine::kCross);
  ASSERT_EQ(study.grids[0].parameters.size(), 2u);
  EXPECT_EQ(study.grids[0].parameters[0].name, "omega0");
  EXPECT_EQ(study.grids[0].parameters[0].values, (std::vector<double>{20, 35}));
  EXPECT_EQ(study.grids[0].parameters[1].name, "nleso/sond.sigma");
  EXPECT_EQ(study.grids[0].parameters[1].values, (std::vector<double>{20, 25, 30}));
  EXPECT_EQ(study.grids[1].combine, GridCombine::kZip);
  EXPECT_EQ(study.grids[1].parameters[1].name, "t_load");
  EXPECT_EQ(study.grids[1].parameters[1].values, (std::vector<double>{5, 6}));

  ASSERT_TRUE(study.samples);
  EXPECT_EQ(study.samples->count, 8);
  EXPECT_EQ(study.samples->method, SampleMethod::kRandom);
  ASSERT_EQ(study.samples->parameters.size(), 3u);
  const auto& lognormal =
      std::get<LogNormalDistribution>(study.samples->parameters[0].distribution);
  EXPECT_EQ(study.samples->parameters[0].name, "noise_variance");
  EXPECT_EQ(lognormal.mu, -10.2);
  EXPECT_EQ(lognormal.sigma, 0.3);
  EXPECT_FALSE(lognormal.truncate);
  const auto& normal = std::get<NormalDistribution>(study.samples->parameters[1].distribution);
  EXPECT_EQ(study.samples->parameters[1].name, "nleso.K_beta");
  EXPECT_EQ(normal.mean, 0.38);
  EXPECT_EQ(normal.standard_deviation, 0.02);
  ASSERT_TRUE(normal.truncate);
  EXPECT_EQ(normal.truncate->low, 0.34);
  EXPECT_EQ(normal.truncate->high, 0.42);
  const auto& uniform = std::get<UniformDistribution>(study.samples->parameters[2].distribution);
  EXPECT_EQ(uniform.low, 0.05);
  EXPECT_EQ(uniform.high, 0.15);

  ASSERT_TRUE(study.seeds);
  EXPECT_EQ(study.seeds->count, 3);
  EXPECT_EQ(study.seeds->parameters, (std::vector<std::string>{"noise_seed"}));
  EXPECT_EQ(study.keep.signals, (std::vector<std::string>{"y_nleso", "y_leso"}));
  EXPECT_EQ(study.keep.decimate, 10);

  EXPECT_EQ(RunCount(study), 288);  // (2 x 3) x 2 x 8 x 3
}

TEST(StudyParserTest, EveryPartKeepsItsOrigin) {
  const std::string path = test_support::SourceDir() + "/tests/study/data/all_constructs.xml";
  const StudySpec spec = ParseStudy(XmlSource::Read(path));
  EXPECT_EQ(spec.path, path);
  EXPECT_EQ(spec.OriginOf({StudySection::kStudy, 0, -1}).where, path + ":5:1");
  EXPECT_EQ(spec.OriginOf({StudySection::kGrid, 0, -1}).where, path + ":6:3");
  EXPECT_EQ(spec.OriginOf({StudySection::kGrid, 0, 1}).where, path + ":8:5");
  EXPECT_EQ(spec.OriginOf({StudySection::kGrid, 1, -1}).where, path + ":10:3");
  EXPECT_EQ(spec.OriginOf({StudySection::kGrid, 1, 0}).where, path + ":11:5");
  EXPECT_EQ(spec.OriginOf({StudySection::kSamples, 0, -1}).where, path + ":14:3");
  EXPECT_EQ(spec.OriginOf({StudySection::kSamples, 0, 2}).where, path + ":17:5");
  EXPECT_EQ(spec.OriginOf({StudySection::kSeeds, 0, -1}).where, path + ":19:3");
  EXPECT_EQ(spec.OriginOf({StudySection::kSeeds, 0, 0}).where, path + ":20:5");
  EXPECT_EQ(spec.OriginOf({StudySection::kKeep, 0, -1}).where, path + ":22:3");
}

TEST(StudyParserTest, Defaults) {
  StudyFiles files;
  const StudySpec spec = files.Parse(R"(<study diagram="d.xml">
  <grid><parameter name="omega0" values="10"/></grid>
</study>)");
  const StudyDefinition& study = spec.definition;
  EXPECT_EQ(study.name, "s");  // the file name without its extension
  EXPECT_EQ(study.seed, 1u);
  EXPECT_EQ(study.grids[0].combine, GridCombine::kCross);
  EXPECT_FALSE(study.samples);
  EXPECT_FALSE(study.seeds);
  EXPECT_TRUE(study.keep.signals.empty());
  EXPECT_EQ(study.keep.decimate, 1);
  EXPECT_EQ(spec.keep.where, "");
  EXPECT_EQ(RunCount(study), 1);
}

TEST(StudyParserTest, RangesListsAndMethods) {
  StudyFiles files;
  const StudyDefinition study = files
                                    .Parse(R"(<study diagram="d.xml" seed="18446744073709551615">
  <grid>
    <parameter name="x" logspace="1 100 5"/>
    <parameter name="y" values="
      1.5   -2e-3
      +4 "/>
    <parameter name="z" linspace="1 0 3"/>
  </grid>
  <samples count="10" method="latin-hypercube">
    <parameter name="J" normal="0.2752 0.02"/>
  </samples>
</study>)")
                                    .definition;
  EXPECT_EQ(study.seed, 18446744073709551615ull);  // the whole 64-bit range, exactly
  EXPECT_EQ(study.grids[0].parameters[0].values.front(), 1);
  EXPECT_EQ(study.grids[0].parameters[0].values[2], 10);
  EXPECT_EQ(study.grids[0].parameters[0].values.back(), 100);
  EXPECT_EQ(study.grids[0].parameters[1].values, (std::vector<double>{1.5, -2e-3, 4}));
  EXPECT_EQ(study.grids[0].parameters[2].values, (std::vector<double>{1, 0.5, 0}));
  EXPECT_EQ(study.samples->method, SampleMethod::kLatinHypercube);
  EXPECT_EQ(RunCount(study), 5 * 3 * 3 * 10);
}

TEST(StudyParserTest, SeedsWithoutParametersVaryTheRunSeed) {
  const StudyDefinition study =
      ParseStudy(XmlSource::Read(test_support::SourceDir() + "/tests/study/data/run_seeds.xml"))
          .definition;
  ASSERT_TRUE(study.seeds);
  EXPECT_EQ(study.seeds->count, 20);
  EXPECT_TRUE(study.seeds->parameters.empty());
  EXPECT_TRUE(StudyRun(study, 0).run_seed);
}

TEST(StudyParserTest, TheDiagramIsRelativeToTheStudysFolder) {
  StudyFiles files;
  files.Write("diagrams/fig.xml", "<diagram/>");
  const std::string path =
      files.Write("studies/deep/s.xml", R"(<study diagram="../../diagrams/fig.xml">
  <seeds count="2"/>
</study>)");
  EXPECT_EQ(ParseStudy(XmlSource::Read(path)).definition.diagram,
            (std::filesystem::path(files.dir()) / "diagrams/fig.xml").string());
}

}  // namespace
}  // namespace blocksim::study_test
