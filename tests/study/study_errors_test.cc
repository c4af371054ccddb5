// One test per kind of bad study file, each checking the exact file:line:column and that the
// message names the element and attribute concerned. Columns are those of the element's '<'
// (attributes have no position of their own).

#include <gtest/gtest.h>

#include "tests/study/study_file_util.h"

namespace blocksim::study_test {
namespace {

class StudyErrorTest : public testing::Test {
 protected:
  // A study of `sections` on d.xml: its first section is on line 2, at column 3.
  static std::string Study(const std::string& sections) {
    return "<study diagram=\"d.xml\">\n" + sections + "\n</study>";
  }
  testing::AssertionResult FailsAt(const std::string& text, const std::string& line_column,
                                   const std::vector<std::string>& fragments) {
    return files_.FailsAt(text, line_column, fragments);
  }

  StudyFiles files_;
};

TEST_F(StudyErrorTest, MalformedXml) {
  EXPECT_TRUE(FailsAt("<study diagram=\"d.xml\">\n  <grid>\n</study>", "3:3", {"malformed XML"}));
}

TEST_F(StudyErrorTest, WrongRoot) {
  EXPECT_TRUE(FailsAt("<!-- c -->\n<diagram/>", "2:1",
                      {"the root element must be <study>, got <diagram>"}));
}

TEST_F(StudyErrorTest, TextInAnElement) {
  EXPECT_TRUE(FailsAt(Study("  <grid>10 20</grid>"), "2:9", {"unexpected text in <grid>"}));
}

TEST_F(StudyErrorTest, UnknownElement) {
  EXPECT_TRUE(FailsAt(
      Study("  <sweep/>"), "2:3",
      {"<study> has no element <sweep>", "(its elements: <grid>, <samples>, <seeds>, <keep>)"}));
  EXPECT_TRUE(FailsAt(Study("  <grid>\n    <value name=\"x\" values=\"1\"/>\n  </grid>"), "3:5",
                      {"<grid> has no element <value>", "<parameter>"}));
  EXPECT_TRUE(FailsAt(Study("  <seeds count=\"2\"><parameter name=\"s\"><x/></parameter></seeds>"),
                      "2:40", {"<parameter> has no element <x>"}));
}

TEST_F(StudyErrorTest, UnknownAttribute) {
  EXPECT_TRUE(FailsAt("<study diagram=\"d.xml\" runs=\"5\"/>", "1:1",
                      {"<study> has no attribute 'runs'", "name, diagram, seed"}));
  EXPECT_TRUE(FailsAt(Study("  <grid>\n    <parameter name=\"x\" value=\"1\"/>\n  </grid>"), "3:5",
                      {"<parameter> has no attribute 'value'", "values, linspace, logspace"}));
  EXPECT_TRUE(FailsAt(Study("  <samples count=\"2\">\n    <parameter name=\"J\" gamma=\"1 2\"/>\n"
                            "  </samples>"),
                      "3:5", {"<parameter> has no attribute 'gamma'"}));
  EXPECT_TRUE(FailsAt(Study("  <keep signals=\"y\" every=\"10\"/>"), "2:3",
                      {"<keep> has no attribute 'every'"}));
}

TEST_F(StudyErrorTest, SectionsOutOfOrderOrRepeated) {
  EXPECT_TRUE(
      FailsAt(Study("  <seeds count=\"2\"/>\n  <grid><parameter name=\"x\" values=\"1\"/></grid>"),
              "3:3", {"<grid> is out of order", "<grid>, <samples>, <seeds>, <keep>"}));
  EXPECT_TRUE(FailsAt(Study("  <seeds count=\"2\"/>\n  <seeds count=\"3\"/>"), "3:3",
                      {"<seeds> appears twice in <study>"}));
}

TEST_F(StudyErrorTest, MissingDiagram) {
  EXPECT_TRUE(FailsAt("<study>\n  <seeds count=\"2\"/>\n</study>", "1:1",
                      {"<study> needs attribute 'diagram'"}));
  EXPECT_TRUE(FailsAt("<study diagram=\"../fig4.xml\">\n  <seeds count=\"2\"/>\n</study>", "1:1",
                      {"attribute 'diagram' of <study>: there is no file '../fig4.xml'",
                       "relative to the study file's folder"}));
  EXPECT_TRUE(FailsAt("<study diagram=\"\">\n  <seeds count=\"2\"/>\n</study>", "1:1",
                      {"there is no file ''"}));
}

TEST_F(StudyErrorTest, BadSeed) {
  EXPECT_TRUE(
      FailsAt("<study diagram=\"d.xml\" seed=\"-1\"/>", "1:1",
              {"attribute 'seed' of <study> must be a whole number from 0 to 2^64-1, got '-1'"}));
  EXPECT_TRUE(FailsAt("<study diagram=\"d.xml\" seed=\"18446744073709551616\"/>", "1:1",
                      {"attribute 'seed' of <study>"}));
}

TEST_F(StudyErrorTest, BadNumbersInAList) {
  EXPECT_TRUE(
      FailsAt(Study("  <grid>\n    <parameter name=\"x\" values=\"10 abc 35\"/>\n  </grid>"), "3:5",
              {"attribute 'values' of <parameter> must be one or more numbers separated by "
               "blanks, got '10 abc 35'"}));
  EXPECT_TRUE(FailsAt(Study("  <grid>\n    <parameter name=\"x\" values=\"10, 20\"/>\n  </grid>"),
                      "3:5", {"attribute 'values' of <parameter>", "got '10, 20'"}));
  EXPECT_TRUE(FailsAt(Study("  <grid>\n    <parameter name=\"x\" values=\" \"/>\n  </grid>"), "3:5",
                      {"attribute 'values' of <parameter> must be one or more numbers"}));
  EXPECT_TRUE(FailsAt(Study("  <grid>\n    <parameter name=\"x\" values=\"1 inf\"/>\n  </grid>"),
                      "3:5", {"attribute 'values' of <parameter>"}));
}

TEST_F(StudyErrorTest, BadLinspaceAndLogspace) {
  const auto grid = [](const std::string& attribute) {
    return Study("  <grid>\n    <parameter name=\"x\" " + attribute + "/>\n  </grid>");
  };
  EXPECT_TRUE(FailsAt(grid("linspace=\"0.5 1.0\""), "3:5",
                      {"attribute 'linspace' of <parameter> must be the numbers 'start stop "
                       "count', got '0.5 1.0'"}));
  EXPECT_TRUE(
      FailsAt(grid("linspace=\"0.5 1.0 2.5\""), "3:5",
              {"attribute 'linspace' of <parameter> needs a whole count as its third number"}));
  EXPECT_TRUE(FailsAt(grid("linspace=\"0.5 1.0 1\""), "3:5",
                      {"attribute 'linspace' of <parameter> needs a count of at least 2 (both "
                       "ends), got 1"}));
  EXPECT_TRUE(
      FailsAt(grid("linspace=\"1 1 5\""), "3:5",
              {"attribute 'linspace' of <parameter> needs two different ends, got 1 twice"}));
  EXPECT_TRUE(FailsAt(grid("linspace=\"0 1 2000000\""), "3:5",
                      {"attribute 'linspace' of <parameter> has a count of 2000000, more than the "
                       "limit of 1000000 runs"}));
  EXPECT_TRUE(FailsAt(grid("logspace=\"0 100 5\""), "3:5",
                      {"attribute 'logspace' of <parameter> needs positive ends, got 0 and 100"}));
  EXPECT_TRUE(FailsAt(grid("logspace=\"-1 -100 5\""), "3:5", {"needs positive ends"}));
}

TEST_F(StudyErrorTest, GridParameterNeedsExactlyOneWayOfGivingValues) {
  EXPECT_TRUE(FailsAt(Study("  <grid>\n    <parameter name=\"x\"/>\n  </grid>"), "3:5",
                      {"<parameter> 'x' needs exactly one of 'values', 'linspace', 'logspace'"}));
  EXPECT_TRUE(
      FailsAt(Study("  <grid>\n    <parameter name=\"x\" values=\"1\" linspace=\"0 1 3\"/>\n"
                    "  </grid>"),
              "3:5", {"needs exactly one of", "got 'values', 'linspace'"}));
  EXPECT_TRUE(FailsAt(Study("  <grid>\n    <parameter values=\"1\"/>\n  </grid>"), "3:5",
                      {"<parameter> needs attribute 'name'"}));
}

TEST_F(StudyErrorTest, BadChoice) {
  EXPECT_TRUE(FailsAt(
      Study("  <grid combine=\"product\"><parameter name=\"x\" values=\"1\"/></grid>"), "2:3",
      {"attribute 'combine' of <grid> must be one of 'cross', 'zip', got 'product'"}));
  EXPECT_TRUE(FailsAt(Study("  <samples count=\"4\" method=\"sobol\">\n"
                            "    <parameter name=\"J\" uniform=\"0 1\"/>\n  </samples>"),
                      "2:3",
                      {"attribute 'method' of <samples> must be one of 'random', "
                       "'latin-hypercube', got 'sobol'"}));
}

TEST_F(StudyErrorTest, ZipOfUnequalLengths) {
  EXPECT_TRUE(FailsAt(Study(R"(  <grid combine="zip">
    <parameter name="omega0" values="10 20 35"/>
    <parameter name="sond_a" linspace="0.5 1.0 6"/>
  </grid>)"),
                      "4:5",
                      {"<parameter> 'sond_a' has 6 values, but 'omega0', the first parameter of "
                       "its zipped grid, has 3"}));
}

TEST_F(StudyErrorTest, EmptySections) {
  EXPECT_TRUE(FailsAt(Study("  <grid/>"), "2:3", {"<grid> has no parameters"}));
  EXPECT_TRUE(FailsAt(Study("  <samples count=\"5\"/>"), "2:3", {"<samples> has no parameters"}));
}

TEST_F(StudyErrorTest, BadCounts) {
  EXPECT_TRUE(FailsAt(Study("  <samples count=\"0\">\n    <parameter name=\"J\" uniform=\"0 1\"/>\n"
                            "  </samples>"),
                      "2:3",
                      {"attribute 'count' of <samples> must be a whole number of at least 1, "
                       "got '0'"}));
  EXPECT_TRUE(
      FailsAt(Study("  <samples>\n    <parameter name=\"J\" uniform=\"0 1\"/>\n  </samples>"),
              "2:3", {"<samples> needs attribute 'count'"}));
  EXPECT_TRUE(
      FailsAt(Study("  <seeds count=\"0\"/>"), "2:3",
              {"attribute 'count' of <seeds> must be a whole number of at least 1, got '0'"}));
  EXPECT_TRUE(FailsAt(Study("  <seeds count=\"2.5\"/>"), "2:3", {"attribute 'count' of <seeds>"}));
}

TEST_F(StudyErrorTest, SampledParameterNeedsExactlyOneDistribution) {
  EXPECT_TRUE(FailsAt(Study("  <samples count=\"4\">\n    <parameter name=\"J\"/>\n  </samples>"),
                      "3:5",
                      {"<parameter> 'J' needs exactly one of 'uniform', 'normal', 'lognormal'"}));
  EXPECT_TRUE(
      FailsAt(Study("  <samples count=\"4\">\n"
                    "    <parameter name=\"J\" uniform=\"0 1\" normal=\"0 1\"/>\n  </samples>"),
              "3:5", {"got 'uniform', 'normal'"}));
}

class DistributionErrorTest : public StudyErrorTest {
 protected:
  // <samples> with one parameter of the given attributes, on line 3.
  static std::string Sampled(const std::string& attributes) {
    return Study("  <samples count=\"4\">\n    <parameter name=\"J\" " + attributes +
                 "/>\n  </samples>");
  }
};

TEST_F(DistributionErrorTest, WrongNumberOfNumbers) {
  EXPECT_TRUE(FailsAt(Sampled("normal=\"0.2752\""), "3:5",
                      {"attribute 'normal' of <parameter> must be the numbers 'mean std', got "
                       "'0.2752'"}));
  EXPECT_TRUE(FailsAt(Sampled("uniform=\"1 2 3\""), "3:5", {"the numbers 'low high'"}));
  EXPECT_TRUE(FailsAt(Sampled("lognormal=\"a b\""), "3:5", {"the numbers 'mu sigma'"}));
  EXPECT_TRUE(FailsAt(Sampled("normal=\"0 1\" truncate=\"1\""), "3:5",
                      {"attribute 'truncate' of <parameter> must be the numbers 'low high'"}));
}

TEST_F(DistributionErrorTest, UniformBoundsOutOfOrder) {
  EXPECT_TRUE(FailsAt(Sampled("uniform=\"0.19 0.12\""), "3:5",
                      {"attribute 'uniform' of <parameter> 'J' needs low < high, got 0.19 0.12"}));
}

TEST_F(DistributionErrorTest, NonPositiveDeviations) {
  EXPECT_TRUE(FailsAt(Sampled("normal=\"0.2752 -0.02\""), "3:5",
                      {"attribute 'normal' of <parameter> 'J' needs a positive standard "
                       "deviation, got -0.02"}));
  EXPECT_TRUE(
      FailsAt(Sampled("normal=\"0.2752 0\""), "3:5", {"positive standard deviation, got 0"}));
  EXPECT_TRUE(FailsAt(Sampled("lognormal=\"-0.94 -0.1\""), "3:5",
                      {"attribute 'lognormal' of <parameter> 'J' needs a positive sigma"}));
}

TEST_F(DistributionErrorTest, BadTruncation) {
  EXPECT_TRUE(
      FailsAt(Sampled("uniform=\"0 1\" truncate=\"0 0.5\""), "3:5",
              {"attribute 'truncate' of <parameter> applies to normal and lognormal only"}));
  EXPECT_TRUE(FailsAt(Sampled("normal=\"1.1882 0.05\" truncate=\"1.4 1.0\""), "3:5",
                      {"attribute 'truncate' of <parameter> 'J' needs low < high, got 1.4 1"}));
  EXPECT_TRUE(FailsAt(Sampled("normal=\"1.1882 0.05\" truncate=\"1 1\""), "3:5",
                      {"needs low < high, got 1 1"}));
  EXPECT_TRUE(FailsAt(Sampled("lognormal=\"0 1\" truncate=\"0 2\""), "3:5",
                      {"attribute 'truncate' of <parameter> 'J' of a lognormal needs a positive "
                       "low end"}));
  EXPECT_TRUE(FailsAt(Sampled("normal=\"0.2752 0.02\" truncate=\"0.4 0.5\""), "3:5",
                      {"attribute 'truncate' of <parameter> 'J' holds a probability of 2.2e-10",
                       "less than 1e-06", "check the interval and its units"}));
}

TEST_F(StudyErrorTest, DuplicateParameterNames) {
  EXPECT_TRUE(FailsAt(
      Study(R"(  <grid>
    <parameter name="omega0" values="10 20"/>
    <parameter name="omega0" values="30"/>
  </grid>)"),
      "4:5", {"<parameter> 'omega0' is varied twice (first at " + files_.dir() + "/s.xml:3:5)"}));
  EXPECT_TRUE(FailsAt(
      Study(R"(  <grid><parameter name="J" values="1"/></grid>
  <samples count="4">
    <parameter name="J" uniform="0 1"/>
  </samples>)"),
      "4:5", {"<parameter> 'J' is varied twice (first at " + files_.dir() + "/s.xml:2:9)"}));
}

TEST_F(StudyErrorTest, SeedParameterThatIsAlsoVaried) {
  EXPECT_TRUE(FailsAt(Study(R"(  <grid><parameter name="noise_seed" values="1 2"/></grid>
  <seeds count="10">
    <parameter name="noise_seed"/>
  </seeds>)"),
                      "4:5",
                      {"<parameter> 'noise_seed' is a seed parameter and also varied",
                       "first at " + files_.dir() + "/s.xml:2:9"}));
  EXPECT_TRUE(FailsAt(Study(R"(  <seeds count="10">
    <parameter name="noise_seed"/>
    <parameter name="noise_seed"/>
  </seeds>)"),
                      "4:5", {"<parameter> 'noise_seed' is seeded twice"}));
}

TEST_F(StudyErrorTest, BadParameterName) {
  EXPECT_TRUE(FailsAt(
      Study("  <grid>\n    <parameter name=\"nleso..omega0\" values=\"1\"/>\n  </grid>"), "3:5",
      {"attribute 'name' of <parameter> 'nleso..omega0' must name a diagram "
       "parameter ('omega0') or a block parameter through its instance path"}));
  EXPECT_TRUE(FailsAt(Study("  <seeds count=\"2\"><parameter name=\"2x\"/></seeds>"), "2:20",
                      {"attribute 'name' of <parameter> '2x'"}));
  EXPECT_TRUE(FailsAt(Study("  <seeds count=\"2\"><parameter name=\"a/.s\"/></seeds>"), "2:20",
                      {"attribute 'name' of <parameter> 'a/.s'"}));
}

TEST_F(StudyErrorTest, StudyThatVariesNothing) {
  EXPECT_TRUE(FailsAt("<study diagram=\"d.xml\">\n  <keep signals=\"y\"/>\n</study>", "1:1",
                      {"<study> varies nothing: give it a <grid>, <samples> or <seeds>"}));
  EXPECT_TRUE(FailsAt("<study diagram=\"d.xml\"/>", "1:1", {"varies nothing"}));
}

TEST_F(StudyErrorTest, TooManyRuns) {
  EXPECT_TRUE(FailsAt(Study(R"(  <grid><parameter name="omega0" linspace="10 80 1000"/></grid>
  <samples count="2000"><parameter name="J" uniform="0 1"/></samples>)"),
                      "1:1",
                      {"<study> has 2000000 runs (1000 grid points x 2000 samples x 1 "
                       "replicate), more than the limit of 1000000"}));
}

TEST_F(StudyErrorTest, BadKeep) {
  const std::string grid = "  <grid><parameter name=\"x\" values=\"1\"/></grid>\n";
  EXPECT_TRUE(FailsAt(Study(grid + "  <keep decimate=\"10\"/>"), "3:3",
                      {"attribute 'decimate' of <keep> thins the kept signals, but <keep> keeps "
                       "none"}));
  EXPECT_TRUE(FailsAt(Study(grid + "  <keep signals=\"y\" decimate=\"0\"/>"), "3:3",
                      {"attribute 'decimate' of <keep> must be a whole number of at least 1"}));
  EXPECT_TRUE(FailsAt(Study(grid + "  <keep signals=\"  \"/>"), "3:3",
                      {"attribute 'signals' of <keep> lists no signals"}));
  EXPECT_TRUE(FailsAt(Study(grid + "  <keep signals=\"y_leso y_nleso y_leso\"/>"), "3:3",
                      {"attribute 'signals' of <keep> lists signal 'y_leso' twice"}));
}

}  // namespace
}  // namespace blocksim::study_test
