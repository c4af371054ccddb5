#include "core/study/counter_random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/base/hash64.h"

namespace blocksim {
namespace {

TEST(CounterRandomTest, SplitMix64MatchesTheReferenceGenerator) {
  // The first words of Vigna's splitmix64.c seeded with 0.
  EXPECT_EQ(SplitMix64Word(0, 0), 0xe220a8397b1dcdafull);
  EXPECT_EQ(SplitMix64Word(0, 1), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(SplitMix64Word(0, 2), 0x06c45d188009454full);
}

TEST(CounterRandomTest, WordsAreHashedAsTheirLittleEndianBytes) {
  EXPECT_EQ(Fnv1a64Word(0x0123456789abcdefull),
            Fnv1a64(std::string("\xef\xcd\xab\x89\x67\x45\x23\x01", 8)));
}

TEST(CounterRandomTest, KeysSeparateSeedsPurposesAndNames) {
  const std::uint64_t key = StreamKey(1, "value", "omega0");
  EXPECT_EQ(StreamKey(1, "value", "omega0"), key);
  EXPECT_NE(StreamKey(2, "value", "omega0"), key);
  EXPECT_NE(StreamKey(1, "stratum", "omega0"), key);
  EXPECT_NE(StreamKey(1, "value", "omega1"), key);
  // The NUL between purpose and name keeps the boundary: "ab"+"c" is not "a"+"bc".
  EXPECT_NE(StreamKey(1, "ab", "c"), StreamKey(1, "a", "bc"));
}

TEST(CounterRandomTest, UnitIntervalIsOpenAndExact) {
  EXPECT_EQ(UnitInterval(0), 0x1p-53);
  EXPECT_EQ(UnitInterval(~std::uint64_t{0}), 1 - 0x1p-53);
  // The top 52 bits, plus half a step: (k + 1/2) / 2^52 whatever the low 12 bits.
  const std::uint64_t k = 0x8000000000001ull;  // 2^51 + 1
  EXPECT_EQ(UnitInterval((k << 12) | 0xfff), (static_cast<double>(k) + 0.5) * 0x1p-52);
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const double u = UnitInterval(SplitMix64Word(7, i));
    EXPECT_GT(u, 0);
    EXPECT_LT(u, 1);
  }
}

std::vector<std::uint64_t> Permutation(std::uint64_t key, std::uint64_t n) {
  std::vector<std::uint64_t> values;
  for (std::uint64_t i = 0; i < n; ++i) values.push_back(PermuteIndex(key, n, i));
  return values;
}

TEST(CounterRandomTest, PermuteIndexPermutesEverySize) {
  // Sizes around powers of two and four, where the network's domain changes.
  for (const std::uint64_t n : {1, 2, 3, 4, 5, 15, 16, 17, 63, 64, 65, 100, 1000, 4097}) {
    for (const std::uint64_t key : {0ull, 1ull, 0xdeadbeefull}) {
      std::vector<std::uint64_t> values = Permutation(key, n);
      std::sort(values.begin(), values.end());
      for (std::uint64_t i = 0; i < n; ++i) ASSERT_EQ(values[i], i) << "n " << n << " key " << key;
    }
  }
}

TEST(CounterRandomTest, PermutationsDependOnTheKeyAndLookShuffled) {
  const std::vector<std::uint64_t> a = Permutation(StreamKey(1, "stratum", "a"), 1000);
  const std::vector<std::uint64_t> b = Permutation(StreamKey(1, "stratum", "b"), 1000);
  EXPECT_NE(a, b);
  // A random permutation has one fixed point on average (Poisson(1): 10 or more has probability
  // about 1e-7), and moves an index far: the mean |pi(i) - i| is n/3.
  int fixed = 0;
  double displacement = 0;
  for (std::uint64_t i = 0; i < a.size(); ++i) {
    fixed += a[i] == i;
    displacement += std::abs(static_cast<double>(a[i]) - static_cast<double>(i));
  }
  EXPECT_LT(fixed, 10);
  EXPECT_NEAR(displacement / 1000, 1000.0 / 3, 30);  // sd of the mean about 7
}

TEST(CounterRandomTest, PermuteIndexOverHugeRangesGivesDistinctValuesInRange) {
  const std::uint64_t n = std::uint64_t{1} << 53;
  std::set<std::uint64_t> values;
  for (std::uint64_t i = 0; i < 10000; ++i) {
    const std::uint64_t value = PermuteIndex(99, n, i);
    EXPECT_LT(value, n);
    values.insert(value);
  }
  EXPECT_EQ(values.size(), 10000u);
}

}  // namespace
}  // namespace blocksim
