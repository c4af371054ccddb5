// Parameter checking in the registry: unknown, missing, wrong kind, whole numbers; the closest
// type name; strict numbers.

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/numbers.h"
#include "core/block_registry.h"

namespace blocksim {
namespace {

struct ProbeSettings {
  double gain = std::nan("");  // required
  int width = 1;
  std::vector<double> c = {1, 2};
  std::string mode = "fast";
  std::uint64_t seed = 7;
};

const ParameterTable<ProbeSettings>& ProbeTable() {
  using S = ProbeSettings;
  static const ParameterTable<S> table(
      "Probe", {Field("gain", &S::gain, "V", "a required number").Rule(Positive()).Required(),
                Field("width", &S::width, "", "output width").Rule(AtLeast(1)),
                Field("c", &S::c, "", "a list"),
                Field("mode", &S::mode, "", "a word").Rule(OneOf({"fast", "slow"})),
                Field("seed", &S::seed, "", "a seed")});
  return table;
}

class Probe final : public Block {
 public:
  explicit Probe(const ProbeSettings& s) : Block("Probe"), settings(ProbeTable().Check(s)) {
    DeclareOutput("y", s.width, "", Feedthrough::None());
  }
  void CalcOutput(int, const Context&, VectorRef y) const override { y.setZero(); }
  ProbeSettings settings;
};

BlockRegistry ProbeRegistry() {
  BlockRegistry registry;
  registry.Add(DescribeBlock<Probe>(ProbeTable(), BlockCategory::kSources, "a test block", "y = 0",
                                    {{"gain", 1.0}}));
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
  EXPECT_EQ(complete.GetSeed("seed"), 7u);
}

TEST(ParameterTable, SpecsComeFromTheTableAndTheStructsDefaults) {
  const std::vector<ParameterSpec> specs = ProbeTable().Specs();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_FALSE(specs[0].default_value);  // required
  EXPECT_EQ(specs[0].unit, "V");
  EXPECT_EQ(specs[0].rule, "must be positive and finite");
  EXPECT_TRUE(specs[0].tunable);
  EXPECT_EQ(std::get<double>(*specs[1].default_value), 1.0);
  EXPECT_FALSE(specs[1].tunable);  // an integer is structural
  EXPECT_EQ(std::get<std::vector<double>>(*specs[2].default_value), (std::vector<double>{1, 2}));
  EXPECT_EQ(specs[3].rule, "must be one of \"fast\", \"slow\"");
  EXPECT_EQ(specs[4].kind, ParameterKind::kSeed);
  EXPECT_TRUE(specs[4].tunable);  // a noise study changes seeds only
}

TEST(ParameterTable, ReadsEveryKindAndWritesThemBack) {
  const Parameters complete = BlockRegistry::Complete(
      *ProbeRegistry().Find("Probe"), {{"gain", 2.5},
                                       {"c", std::vector<double>{3}},
                                       {"mode", std::string("slow")},
                                       {"seed", std::uint64_t{18446744073709551615ull}}});
  const ProbeSettings s = ProbeTable().Read(complete);
  EXPECT_EQ(s.gain, 2.5);
  EXPECT_EQ(s.c, (std::vector<double>{3}));
  EXPECT_EQ(s.mode, "slow");
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  const Parameters back = ProbeTable().Values(s);
  EXPECT_EQ(back.GetSeed("seed"), s.seed);
  EXPECT_EQ(back.GetText("mode"), "slow");
}

TEST(ParameterTable, SettingsBuiltInCxxAreCheckedByTheSameRules) {
  auto probe = [](ProbeSettings s) { return Probe(s); };
  try {
    probe({});
    FAIL() << "a missing required parameter must be refused";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "gain");
    EXPECT_EQ(e.message(), "parameter 'gain' of Probe is required (a required number), got nan");
  }
  try {
    probe({.gain = -1});
    FAIL() << "a broken rule must be refused";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.message(), "parameter 'gain' of Probe must be positive and finite, got -1");
  }
  try {
    probe({.gain = 1, .c = {1, std::nan("")}});
    FAIL() << "a NaN element must be refused";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.message(), "parameter 'c' of Probe must be finite in every element, got [1 nan]");
  }
  try {
    probe({.gain = 1, .mode = "medium"});
    FAIL() << "a text outside its choices must be refused";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "mode");
  }
  EXPECT_EQ(probe({.gain = 1}).settings.width, 1);
}

TEST(Registry, EachKindOfBadParameterNamesIt) {
  EXPECT_EQ(MakeError({}), "gain: error: Probe needs parameter 'gain' (a required number)");
  EXPECT_EQ(
      MakeError({{"gain", 1.0}, {"gian", 2.0}}),
      "gian: error: Probe has no parameter 'gian' (its parameters: gain, width, c, mode, seed)");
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
