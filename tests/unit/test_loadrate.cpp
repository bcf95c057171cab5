// GoogleTest of the quasi-static loading controller kernel (physics/loadrate.h)
#include "physics/loadrate.h"

#include <gtest/gtest.h>

using namespace ROCKDEM;

TEST(LoadRate, ForceRatioIsTheRatioOfTheMeans)
{
  // 4 bodies with |F| summing to 2 N (0.5 N each), 10 interactions summing to 1000 N
  EXPECT_DOUBLE_EQ(force_ratio(2.0, 4.0, 1000.0, 10.0), 0.5 / 100.0);
  EXPECT_EQ(force_ratio(2.0, 0.0, 1000.0, 10.0), 0.0);    // no bodies, no ratio
  EXPECT_EQ(force_ratio(2.0, 4.0, 0.0, 0.0), 0.0);        // no interactions, no NaN
}

TEST(LoadRate, SpeedsUpInEquilibriumUpToTheCap)
{
  RateParams p;
  p.ratio = 1e-3;
  double f = 1.0;
  for (int k = 0; k < 3; k++) f = next_rate(p, 1e-5, f);
  EXPECT_DOUBLE_EQ(f, 1.25 * 1.25 * 1.25);
  for (int k = 0; k < 100; k++) f = next_rate(p, 1e-5, f);
  EXPECT_DOUBLE_EQ(f, p.fmax);
}

TEST(LoadRate, SlowsDownAtOnceWhenTheRatioRises)
{
  RateParams p;
  p.ratio = 1e-3;
  EXPECT_DOUBLE_EQ(next_rate(p, 2e-3, 8.0), 4.0);
  // never below the base speed
  EXPECT_DOUBLE_EQ(next_rate(p, 1.0, 1.5), 1.0);
}

TEST(LoadRate, HoldsInTheDeadBand)
{
  RateParams p;
  p.ratio = 1e-3;
  EXPECT_DOUBLE_EQ(next_rate(p, 0.6e-3, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(next_rate(p, 1e-3, 3.0), 3.0);      // at the ratio: not above it
  EXPECT_DOUBLE_EQ(next_rate(p, 0.5e-3, 3.0), 3.0);    // at half: not below it
}
