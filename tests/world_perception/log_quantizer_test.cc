// LogQuantizer returns exactly the server's formula, on random distances,
// at and next to every band edge, and outside its table.
#include "service/world/perception/log_quantizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ss2d {
namespace {

TEST(LogQuantizerTest, EqualsTheFormulaEverywhere) {
  for (const double step : {0.1, 0.01, 0.05}) {
    const LogQuantizer q(step);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> near(0.0, 20.0);
    std::uniform_real_distribution<double> far(0.0, 300.0);
    for (int i = 0; i < 200000; ++i) {
      const double x = i % 2 == 0 ? near(rng) : far(rng);
      ASSERT_EQ(q.Quantize(x), LogQuantizer::Reference(x, step)) << "x " << x << " step " << step;
    }
    // Each band's edge: the formula's level changes within a few doubles of
    // exp((k - 1/2) step) - EPS; the doubles around it.
    int changes = 0;
    for (int k = static_cast<int>(std::log(LogQuantizer::kMinX) / step) + 1;
         k <= static_cast<int>(std::log(LogQuantizer::kMaxX) / step); ++k) {
      double y = std::exp((k - 0.5) * step) - 1e-10;
      for (int u = 0; u < 4; ++u) y = std::nextafter(y, 0.0);
      double prev = LogQuantizer::Reference(y, step);
      for (int u = 0; u < 9; ++u, y = std::nextafter(y, 1e9)) {
        ASSERT_EQ(q.Quantize(y), LogQuantizer::Reference(y, step)) << "x " << y << " k " << k;
        changes += LogQuantizer::Reference(y, step) != prev;
        prev = LogQuantizer::Reference(y, step);
      }
    }
    EXPECT_GT(changes, 10);  // the 9 doubles did straddle edges
    // Outside the table: the formula.
    for (const double x : {0.0, 0.005, 251.0, 1e4}) {
      EXPECT_EQ(q.Quantize(x), LogQuantizer::Reference(x, step));
    }
  }
}

TEST(LogQuantizerTest, IsTheServersDistanceQuantization) {
  // 20 m at step 0.1: exp(30 * 0.1) = 20.0855, the server's reported 20.1
  // after its 0.1 rounding; 0 stays near 0.
  const LogQuantizer q(0.1);
  EXPECT_NEAR(q.Quantize(20.0), std::exp(3.0), 1e-12);
  EXPECT_LT(q.Quantize(0.0), 1e-9);
}

}  // namespace
}  // namespace ss2d
