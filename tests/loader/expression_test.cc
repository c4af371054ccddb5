#include "core/loader/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

using Strings = std::vector<std::string>;

Scope MotorScope() {
  Scope scope;
  scope.Define("omega0", 35);
  scope.Define("Kt", 1.1882);
  scope.Define("L", 0.82);
  scope.Define("J", 0.2752);
  scope.Define("N", 3);
  return scope;
}

double Eval(const std::string& text) { return EvaluateNumber(text, MotorScope(), {"f:1:1"}, "x"); }

TEST(ExpressionTest, EvaluatesOverTheScope) {
  EXPECT_EQ(Eval("3*omega0"), 105);
  EXPECT_EQ(Eval("omega0^2"), 1225);
  EXPECT_EQ(Eval("omega0 - 5"), 30);
  EXPECT_DOUBLE_EQ(Eval("Kt/(L*J*N)"), 1.1882 / (0.82 * 0.2752 * 3));
  EXPECT_EQ(Eval("min(omega0, 2)"), 2);
  EXPECT_DOUBLE_EQ(Eval("sqrt(omega0)"), std::sqrt(35.0));
}

TEST(ExpressionTest, ConstantsAreTheExactDoubles) {
  // M_PI and M_E are the doubles nearest pi and e; muParser's own _pi is 3.141592653589.
  EXPECT_EQ(Eval("_pi"), M_PI);
  EXPECT_EQ(Eval("pi"), M_PI);
  EXPECT_EQ(Eval("2*_pi"), 2 * M_PI);
  EXPECT_EQ(Eval("_e"), M_E);
}

TEST(ExpressionTest, InfinityIsAConstantAndOverflowIsNamed) {
  EXPECT_EQ(Eval("inf"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(Eval("-inf"), -std::numeric_limits<double>::infinity());
  // Blanks around it, a carriage return among them (a fuzzing run's input), change nothing.
  EXPECT_EQ(Eval("\r inf\t"), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(test_support::FailsAt([] { Eval("1e400"); }, "f:1:1",
                                    {"x: the number '1e400' overflows: doubles end at 1.8e308"}));
  EXPECT_TRUE(test_support::FailsAt([] { Eval("-2.5e+309 * N"); }, "f:1:1",
                                    {"the number '2.5e+309' overflows"}));
  EXPECT_TRUE(
      test_support::FailsAt([] { Eval("inf - inf"); }, "f:1:1", {"'inf - inf' is not finite"}));
  EXPECT_EQ(Eval("1e-400"), 0);  // underflow is a zero, as in any double arithmetic
}

TEST(ExpressionTest, PlainNumbersAreExact) {
  EXPECT_EQ(Eval("1e-4"), 1e-4);
  EXPECT_EQ(Eval("0.1"), 0.1);
  EXPECT_EQ(Eval(" -2.5 "), -2.5);
}

TEST(ExpressionTest, ListsSplitOnCommasWhenThereAreAny) {
  EXPECT_EQ(SplitList("a - b, c"), (Strings{"a - b", "c"}));
  EXPECT_EQ(SplitList("1,2 , 3"), (Strings{"1", "2", "3"}));
  EXPECT_EQ(SplitList("min(a,b)"), (Strings{"min(a,b)"}));  // a comma inside () is no separator
}

TEST(ExpressionTest, ListsWithoutCommasSplitBetweenCompleteOperands) {
  EXPECT_EQ(SplitList("0.5 0.125 0.0625"), (Strings{"0.5", "0.125", "0.0625"}));
  EXPECT_EQ(SplitList("  3*w   w^2 "), (Strings{"3*w", "w^2"}));
  EXPECT_EQ(SplitList("a - b"), (Strings{"a - b"}));
  EXPECT_EQ(SplitList("2 * a"), (Strings{"2 * a"}));
  EXPECT_EQ(SplitList("1 -2"), (Strings{"1", "-2"}));  // a sign that sticks to its operand
  EXPECT_EQ(SplitList("1 - 2"), (Strings{"1 - 2"}));
  EXPECT_EQ(SplitList("-a"), (Strings{"-a"}));
  EXPECT_EQ(SplitList("(a + 1) (b)"), (Strings{"(a + 1)", "(b)"}));
  EXPECT_EQ(SplitList("min(a, b) 2"), (Strings{"min(a, b)", "2"}));
  EXPECT_EQ(SplitList("(1 2)"), (Strings{"(1 2)"}));
}

TEST(ExpressionTest, EvaluatesVectors) {
  const Scope scope = MotorScope();
  EXPECT_EQ(EvaluateVector("3*omega0 3*omega0^2 omega0^3", scope, {}, "c"),
            (std::vector<double>{105, 3675, 42875}));
  EXPECT_EQ(EvaluateVector("omega0 - 5, -1", scope, {}, "c"), (std::vector<double>{30, -1}));
  EXPECT_EQ(EvaluateVector("7", scope, {}, "c"), (std::vector<double>{7}));
}

TEST(ExpressionTest, UndefinedNameListsTheNamesInScope) {
  EXPECT_TRUE(test_support::FailsAt(
      [] { Eval("2*omega1"); }, "f:1:1",
      {"x: undefined name 'omega1' in '2*omega1'", "names defined here: omega0, Kt, L, J, N"}));
}

TEST(ExpressionTest, SyntaxErrorsGiveTheLibrarysMessageAndPosition) {
  EXPECT_TRUE(
      test_support::FailsAt([] { Eval("3*"); }, "f:1:1",
                            {"x: cannot evaluate '3*': Unexpected end of expression at position"}));
  EXPECT_TRUE(test_support::FailsAt([] { Eval("(1"); }, "f:1:1",
                                    {"x: cannot evaluate '(1'", "parenthesis", "position"}));
}

TEST(ExpressionTest, RejectsEmptyTextsListsAndNonFiniteResults) {
  EXPECT_TRUE(test_support::FailsAt([] { Eval("  "); }, "f:1:1", {"x is empty"}));
  EXPECT_TRUE(
      test_support::FailsAt([] { Eval("1 2"); }, "f:1:1", {"x must be one number, got 2 values"}));
  EXPECT_TRUE(
      test_support::FailsAt([] { Eval("1, 2"); }, "f:1:1", {"x must be one number, got 2 values"}));
  EXPECT_TRUE(test_support::FailsAt([] { Eval("1/(N-3)"); }, "f:1:1",
                                    {"x: '1/(N-3)' is not finite (inf)"}));
}

TEST(ExpressionTest, VectorElementErrorsNameTheElement) {
  EXPECT_TRUE(test_support::FailsAt([] { EvaluateVector("1, q, 3", MotorScope(), {"f:2:2"}, "c"); },
                                    "f:2:2", {"c, element 2 of 3: undefined name 'q'"}));
  EXPECT_TRUE(test_support::FailsAt([] { EvaluateVector("1,,3", MotorScope(), {"f:2:2"}, "c"); },
                                    "f:2:2", {"c, element 2 of 3 is empty"}));
}

TEST(ExpressionTest, ParameterNamesMustBeIdentifiersFreeForUse) {
  EXPECT_FALSE(CheckParameterName("omega_0"));
  EXPECT_FALSE(CheckParameterName("_x1"));
  EXPECT_TRUE(CheckParameterName("2x"));
  EXPECT_TRUE(CheckParameterName("a-b"));
  EXPECT_TRUE(CheckParameterName(""));
  EXPECT_TRUE(CheckParameterName("sin"));  // a function of the expression language
  EXPECT_TRUE(CheckParameterName("_pi"));  // one of its constants
  EXPECT_TRUE(CheckParameterName("pi"));   // and of blocksim's
  EXPECT_TRUE(CheckParameterName("inf"));
}

}  // namespace
}  // namespace blocksim::loader_test
