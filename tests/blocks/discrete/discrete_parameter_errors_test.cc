// A bad parameter of each discrete block, written in a diagram file, is reported at the
// <block> element's file:line:column with the block's name, its type and the parameter.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "blocks/standard_blocks.h"
#include "core/base/errors.h"
#include "core/loader/diagram_loader.h"

namespace blocksim {
namespace {

struct BadParameter {
  std::string type;
  std::string attributes;  // of the <block>, one of them bad
  std::string parameter;
  std::string rule;  // a fragment of the message
};

class DiscreteParameterErrors : public ::testing::TestWithParam<BadParameter> {};

TEST_P(DiscreteParameterErrors, NameFileLineColumnBlockAndParameter) {
  const BadParameter& bad = GetParam();
  const std::string path = ::testing::TempDir() + "/bad_" + bad.type + "_" + bad.parameter + ".xml";
  std::ofstream(path) << "<diagram>\n  <blocks>\n    <block name=\"x\" type=\"" << bad.type << "\" "
                      << bad.attributes << "/>\n  </blocks>\n</diagram>\n";
  try {
    LoadDiagram(path, StandardBlocks());
    ADD_FAILURE() << "no error for " << bad.attributes;
  } catch (const Error& e) {
    EXPECT_EQ(e.origin().where, path + ":3:5") << e.what();
    const std::string named = "block 'x': parameter '" + bad.parameter + "' of " + bad.type;
    EXPECT_NE(e.message().find(named), std::string::npos) << e.what();
    EXPECT_NE(e.message().find(bad.rule), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(
    Blocks, DiscreteParameterErrors,
    ::testing::Values(
        BadParameter{"UnitDelay", "period=\"-1\"", "period", "must be positive"},
        BadParameter{"UnitDelay", "x0=\"1 2\"", "x0", "got 2"},
        BadParameter{"DiscreteIntegrator", "method=\"euler\"", "method", "must be one of"},
        BadParameter{"DiscreteIntegrator", "lower=\"1\" upper=\"0\"", "upper", "below lower"},
        BadParameter{"DiscreteStateSpace", "A=\"1 2\" B=\"1\" C=\"1\"", "A", "n * n"},
        BadParameter{"DiscreteTransferFunction", "denominator=\"0 1\"", "denominator",
                     "nonzero first"},
        BadParameter{"DiscreteFilter", "numerator=\"1\" offset=\"-0.5\"", "offset", "non-negative"},
        BadParameter{"DiscreteLeso", "w0=\"35\" b0=\"1\" period=\"0\"", "period",
                     "must be positive"},
        BadParameter{"DiscreteNleso",
                     "w0=\"35\" b0=\"1\" c=\"1 1\" K_alpha=\"1\" alpha=\"0.5\" period=\"1e-3\"",
                     "c", "3 weights"},
        BadParameter{"DiscreteSond", "a=\"2\" b=\"1\" c=\"1\" sigma=\"1\"", "a", "must be"},
        BadParameter{"Pid", "lower=\"1\" upper=\"-1\"", "lower", "below upper"},
        BadParameter{"Pid", "anti_windup=\"yes\"", "anti_windup", "must be one of"},
        BadParameter{"DiscretePid", "method=\"rk4\"", "method", "must be one of"},
        BadParameter{"DiscretePid", "N=\"0\"", "N", "must be positive"}),
    [](const ::testing::TestParamInfo<BadParameter>& info) {
      return info.param.type + "_" + info.param.parameter;
    });

}  // namespace
}  // namespace blocksim
