// FastRandom: the sequence is fixed by the seed, Uniform01 stays in [0, 1)
// and is flat, Below(n) covers [0, n) evenly, and the <random>
// distributions accept it.
#include "service/world/perception/fast_random.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace ss2d {
namespace {

TEST(FastRandomTest, TheSeedFixesTheSequence) {
  FastRandom a(7), b(7), c(8);
  int same_as_other_seed = 0;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a();
    EXPECT_EQ(x, b());
    same_as_other_seed += x == c();
  }
  EXPECT_EQ(same_as_other_seed, 0);
  FastRandom zero(0);
  EXPECT_NE(zero(), zero());  // a zero seed still gives a live state
}

TEST(FastRandomTest, UniformIsFlatInTheUnitInterval) {
  FastRandom r(20261222);
  constexpr int kDraws = 200000;
  std::vector<int> bins(10, 0);
  double sum = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = r.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ++bins[static_cast<size_t>(u * 10.0)];
  }
  EXPECT_NEAR(sum / kDraws, 0.5, 0.005);
  for (const int b : bins) EXPECT_NEAR(b, kDraws / 10, kDraws / 100);  // 5 sigma is ~670
}

TEST(FastRandomTest, BelowCoversEveryValueEvenly) {
  FastRandom r(3);
  constexpr size_t kN = 7;
  constexpr int kDraws = 70000;
  std::vector<int> counts(kN, 0);
  for (int i = 0; i < kDraws; ++i) {
    const size_t v = r.Below(kN);
    ASSERT_LT(v, kN);
    ++counts[v];
  }
  for (const int c : counts) EXPECT_NEAR(c, kDraws / static_cast<int>(kN), 500);
  EXPECT_EQ(r.Below(1), 0u);
}

TEST(FastRandomTest, StandardDistributionsTakeIt) {
  FastRandom r(11);
  std::discrete_distribution<size_t> pick({1.0, 0.0, 3.0});
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 40000; ++i) ++counts[pick(r)];
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(static_cast<double>(counts[2]) / counts[0], 3.0, 0.2);
}

}  // namespace
}  // namespace ss2d
