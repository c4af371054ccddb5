// A bad parameter of every function, nonlinear, table, delay and source block, written in a diagram
// file, is rejected at the block's file:line:column with a message naming the block and the
// parameter.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "blocks/standard_blocks.h"
#include "core/base/errors.h"
#include "core/loader/diagram_loader.h"

namespace blocksim {
namespace {

struct BadParameter {
  std::string type;
  std::string attributes;  // as written in the <block> element
  std::string parameter;
  std::string rule;  // a fragment of the message
};

const std::vector<BadParameter>& Cases() {
  static const std::vector<BadParameter> cases = {
      {"Fcn", R"(expression="2*(u")", "expression", "cannot be used"},
      {"Math", R"(function="cbrt")", "function", "must be one of"},
      {"Abs", R"(width="0")", "width", "must be at least 1"},
      {"MinMax", R"(function="median")", "function", "must be one of"},
      {"TransportDelay", R"(delay="-1")", "delay", "must be positive"},
      {"Switch", R"(criterion="=")", "criterion", "must be one of"},
      {"Relay", R"(on_point="0" off_point="1")", "off_point", "must be at most on_point"},
      {"DeadZone", R"(lower="1" upper="0")", "lower", "must be below upper"},
      {"RateLimiter", R"(rising="0")", "rising", "must be positive"},
      {"Backlash", R"(deadband="-0.1")", "deadband", "must be non-negative"},
      {"Quantizer", R"(quantum="0")", "quantum", "must be positive"},
      {"Compare", R"(relation="=")", "relation", "must be one of"},
      {"LogicalOperator", R"(op="NOT" inputs="2")", "inputs", "must be 1 for NOT"},
      {"Lookup1D", R"(breakpoints="0 2 1" table="0 1 2")", "breakpoints", "must increase strictly"},
      {"Lookup2D", R"(table="1 2 3")", "table", "needs 4 values"},
      {"Pulse", R"(duty="1.5")", "duty", "between 0 and 1"},
      {"Chirp", R"(sweep_time="0")", "sweep_time", "must be positive"},
      {"UniformNoise", R"(minimum="1" maximum="0")", "maximum", "must be at least minimum"},
      {"Signal", R"(times="0 1" values="1 2 3")", "values", "needs 2 values"},
      {"FromFile", R"(file="no/such/file.csv")", "file", "cannot be opened"},
  };
  return cases;
}

TEST(LibraryBadParameters, RejectedAtTheBlockWithItsNameAndParameter) {
  const auto dir = std::filesystem::temp_directory_path() / "blocksim_library_bad_parameters";
  std::filesystem::create_directories(dir);
  for (const BadParameter& c : Cases()) {
    SCOPED_TRACE(c.type);
    const std::string path = (dir / (c.type + ".xml")).string();
    std::ofstream(path) << "<diagram name=\"bad\">\n  <blocks>\n    <block name=\"b\" type=\""
                        << c.type << "\" " << c.attributes << "/>\n  </blocks>\n</diagram>\n";
    try {
      LoadDiagram(path, StandardBlocks());
      ADD_FAILURE() << "loaded";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.origin().where, path + ":3:5") << e.what();
      EXPECT_EQ(e.parameter(), c.parameter) << e.what();
      EXPECT_NE(e.message().find("block 'b'"), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("'" + c.parameter + "' of " + c.type), std::string::npos)
          << e.what();
      EXPECT_NE(e.message().find(c.rule), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace blocksim
