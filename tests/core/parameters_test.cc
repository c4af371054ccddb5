// Parameter checking in the registry: unknown, missing, wrong kind, whole numbers; the closest
// type name; strict numbers.

#include <gtest/gtest.h>

#include "core/block_registry.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

class Probe final : public Block {
 public:
  explicit Probe(const Parameters& p) : Block("Probe") {
    DeclareOutput("y", p.GetInteger("width"), "", Feedthrough::None());
  }
  void CalcOutput(int, const Context&, VectorRef y) const override { y.setZero(); }
};

BlockRegistry ProbeRegistry() {
  BlockRegistry registry;
  registry.Add({"Probe", "sources", "a test block", "y = 0",
                {Number("gain", std::nullopt, "V", "a required number"),
                 Integer("width", 1, "output width"),
                 Vector("c", std::vector<double>{1, 2}, "", "a list"),
                 Text("mode", std::string("fast"), "a word")},
                [](const Parameters& p) { return std::make_unique<Probe>(p); }});
  return registry;
}

std::string MakeError(const Parameters& given) {
  try {
    ProbeRegistry().Make("Probe", given);
  } catch (const ParameterError& error) {
    return error.parameter() + ": " + error.what();
  }
  return "no error";
}

TEST(Registry, DefaultsFillWhatIsNotGiven) {
  const BlockRegistry registry = ProbeRegistry();
  const Parameters complete = BlockRegistry::Complete(*registry.Find("Probe"), {{"gain", 2.0}});
  EXPECT_EQ(complete.GetNumber("gain"), 2.0);
  EXPECT_EQ(complete.GetInteger("width"), 1);
  EXPECT_EQ(complete.GetVector("c"), (std::vector<double>{1, 2}));
  EXPECT_EQ(complete.GetText("mode"), "fast");
}

TEST(Registry, EachKindOfBadParameterNamesIt) {
  EXPECT_EQ(MakeError({}), "gain: error: Probe needs parameter 'gain' (a required number)");
  EXPECT_EQ(MakeError({{"gain", 1.0}, {"gian", 2.0}}),
            "gian: error: Probe has no parameter 'gian' (its parameters: gain, width, c, mode)");
  EXPECT_EQ(MakeError({{"gain", std::string("x")}}),
            "gain: error: parameter 'gain' of Probe must be a number, got \"x\"");
  EXPECT_EQ(MakeError({{"gain", std::vector<double>{1, 2}}}),
            "gain: error: parameter 'gain' of Probe must be a number, got [1 2]");
  EXPECT_EQ(MakeError({{"gain", 1.0}, {"width", 2.5}}),
            "width: error: parameter 'width' must be a whole number, got 2.5");
}

TEST(Registry, UnknownTypeSuggestsTheClosestName) {
  try {
    ProbeRegistry().Make("Prbe", {});
    FAIL() << "expected an error";
  } catch (const CompileError& error) {
    EXPECT_STREQ(error.what(), "error: unknown block type 'Prbe' (did you mean 'Probe'?)");
  }
}

TEST(Numbers, ParseIsStrictAndFormatRoundTrips) {
  EXPECT_EQ(ParseNumber("1e-4"), 1e-4);
  EXPECT_EQ(ParseNumber(" +2.5 "), 2.5);
  EXPECT_EQ(ParseNumber("-0.3"), -0.3);
  EXPECT_FALSE(ParseNumber("1,5"));
  EXPECT_FALSE(ParseNumber("12V"));
  EXPECT_FALSE(ParseNumber(""));
  EXPECT_FALSE(ParseNumber("0x10"));
  EXPECT_EQ(FormatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatNumber(0.3), "0.3");
  EXPECT_EQ(FormatNumber(1e-6), "1e-06");
}

}  // namespace
}  // namespace blocksim
