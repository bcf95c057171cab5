// GoogleTest of the running peak of a sampled record (physics/peak.h)
#include "physics/peak.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace ROCKDEM;

namespace {
// numpy's argmax over the finite values: the index of the first largest one
int first_argmax(const std::vector<double> &v)
{
  int k = -1;
  for (int i = 0; i < (int) v.size(); i++)
    if (!std::isnan(v[i]) && (k < 0 || v[i] > v[k])) k = i;
  return k;
}
}    // namespace

TEST(RunningPeak, FirstLargestSampleHoldsThePeakAndItsCompanions)
{
  const std::vector<double> s{0.0, 1.0, 3.0, 2.0, 3.0, 2.5, 1.0};
  RunningPeak p(2);
  for (int i = 0; i < (int) s.size(); i++) {
    const double c[2] = {10.0 * i, -double(i)};
    p.add(100 * i, s[i], c);
  }
  const int k = first_argmax(s);
  ASSERT_EQ(k, 2);
  EXPECT_EQ(p.value(), 3.0);
  EXPECT_EQ(p.step(), 200);    // the tie at step 400 does not move it
  EXPECT_EQ(p.companion(0), 20.0);
  EXPECT_EQ(p.companion(1), -2.0);
  EXPECT_EQ(p.samples(), 7);
}

TEST(RunningPeak, EmptyThenNegativeRecord)
{
  RunningPeak p(1);
  EXPECT_TRUE(p.empty());
  EXPECT_EQ(p.value(), 0.0);
  EXPECT_EQ(p.step(), -1);
  const double c = 5.0;
  EXPECT_TRUE(p.add(0, -4.0, &c));    // a first sample below 0 is the peak so far
  EXPECT_EQ(p.value(), -4.0);
  EXPECT_FALSE(p.add(10, -5.0, &c));
  EXPECT_TRUE(p.add(20, -1.0, &c));
  EXPECT_EQ(p.step(), 20);
}

TEST(RunningPeak, SkipsNaNAndTheStepAlreadyTaken)
{
  RunningPeak p(0);
  p.add(0, 1.0, nullptr);
  // a run's setup offers the step the previous run ended on again (with its value)
  EXPECT_FALSE(p.add(0, 9.0, nullptr));
  EXPECT_FALSE(p.add(100, std::numeric_limits<double>::quiet_NaN(), nullptr));
  EXPECT_EQ(p.samples(), 1);
  EXPECT_TRUE(p.add(200, 2.0, nullptr));
  EXPECT_EQ(p.value(), 2.0);
  EXPECT_EQ(p.samples(), 2);
}

TEST(RunningPeak, PackUnpackRoundTripsAndRefusesAnotherShape)
{
  RunningPeak a(2), b(2), c(1);
  const double x[2] = {0.25, 7.0};
  a.add(300, 4.5, x);
  a.add(400, 1.0, x);
  const auto s = a.pack();
  ASSERT_TRUE(b.unpack(s.data(), (int) s.size()));
  EXPECT_EQ(b.value(), 4.5);
  EXPECT_EQ(b.step(), 300);
  EXPECT_EQ(b.samples(), 2);
  EXPECT_EQ(b.last_step(), 400);
  EXPECT_EQ(b.companion(0), 0.25);
  EXPECT_EQ(b.companion(1), 7.0);
  // the restored peak goes on as the original would
  EXPECT_FALSE(b.add(400, 99.0, x));
  EXPECT_TRUE(b.add(500, 5.0, x));
  EXPECT_FALSE(c.unpack(s.data(), (int) s.size()));
}

TEST(RunningPeak, FreezeKeepsThePeakBeforeTheEventAndTheLargestSince)
{
  // a Brazilian record: the disk splits at step 400, jaws load the halves again after it
  const std::vector<double> F{0.0, 5.0, 9.0, 8.0, 2.0, 6.0, 12.0, 3.0};
  RunningPeak p(1);
  for (int i = 0; i < (int) F.size(); i++) {
    const double c = i;
    const bool top = p.add(100 * i, F[i], &c);
    if (!top && F[i] < 0.3 * p.value()) p.freeze(F[i]);
  }
  EXPECT_TRUE(p.frozen());
  EXPECT_EQ(p.value(), 9.0);
  EXPECT_EQ(p.step(), 200);
  EXPECT_EQ(p.companion(0), 2.0);
  EXPECT_EQ(p.freeze_step(), 400);
  EXPECT_EQ(p.after(), 12.0);
  // the state round-trips with the event
  RunningPeak q(1);
  const auto s = p.pack();
  ASSERT_TRUE(q.unpack(s.data(), (int) s.size()));
  EXPECT_TRUE(q.frozen());
  EXPECT_EQ(q.freeze_step(), 400);
  EXPECT_EQ(q.after(), 12.0);
  const double c = 0.0;
  q.add(800, 20.0, &c);
  EXPECT_EQ(q.value(), 9.0);
  EXPECT_EQ(q.after(), 20.0);
}
