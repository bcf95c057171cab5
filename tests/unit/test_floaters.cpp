// GoogleTest of the floater-elimination kernel (physics/floaters.h)
#include "physics/floaters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace ROCKDEM;

namespace {
// a disk of radius 1 at the origin in a cage of three disks of radius 1 at distance 2.2
// (gaps 0.2), tags 1 (centre), 2..4 (cage)
struct Cage {
  std::vector<double> x, y, r;
  Cage()
  {
    x = {0.0};
    y = {0.0};
    r = {1.0};
    for (int k = 0; k < 3; k++) {
      const double a = 2.0 * M_PI * k / 3.0;
      x.push_back(2.2 * std::cos(a));
      y.push_back(2.2 * std::sin(a));
      r.push_back(1.0);
    }
  }
};
}    // namespace

TEST(Floaters, CagedDiskGrowsToTouchItsThirdNeighbour)
{
  Cage c;
  FloaterParams p;
  p.overlap = 1e-3;
  p.max_growth = 0.3;
  std::vector<char> grow = {1, 0, 0, 0};
  c.x[0] = 0.05;    // off centre: it moves to the middle of its cage
  const FloaterResult res = grow_floaters(4, c.x.data(), c.y.data(), c.r.data(), grow, p, Box2D());
  EXPECT_EQ(res.floaters, 1);
  EXPECT_EQ(res.grown, 1);
  EXPECT_EQ(res.left, 0);
  // gap 0.2 closed plus an overlap of 1e-3 of the old radius
  EXPECT_NEAR(c.r[0], 1.2 + 1e-3, 1e-8);
  EXPECT_NEAR(c.x[0], 0.0, 1e-8);
  EXPECT_NEAR(c.y[0], 0.0, 1e-8);
  EXPECT_NEAR(res.max_rel_growth, 0.201, 1e-8);
  // the cage disks did not grow, and now the centre has three contacts
  for (int k = 1; k < 4; k++) EXPECT_EQ(c.r[k], 1.0);
  EXPECT_EQ(count_floaters(4, c.x.data(), c.y.data(), c.r.data(), grow, p, Box2D()), 0);
}

TEST(Floaters, GrowthCapLeavesWideCages)
{
  Cage c;
  FloaterParams p;
  p.max_growth = 0.1;    // the gap is 0.2: beyond the cap
  std::vector<char> grow = {1, 0, 0, 0};
  const FloaterResult res = grow_floaters(4, c.x.data(), c.y.data(), c.r.data(), grow, p, Box2D());
  EXPECT_EQ(res.floaters, 1);
  EXPECT_EQ(res.grown, 0);
  EXPECT_EQ(res.left, 1);
  EXPECT_EQ(c.r[0], 1.0);
}

TEST(Floaters, BoxSidesCountAsContacts)
{
  // a disk of radius 1 in the corner of a box, touching both sides, with a disk beside it
  // and one above it at a gap of 0.1: two contacts (the sides); the largest circle touching
  // both sides and the neighbours has its centre at (rho, rho), rho^2 - 10.2 rho + 9.61 = 0
  std::vector<double> x = {1.0, 3.1, 1.0}, y = {1.0, 1.0, 3.1}, r = {1.0, 1.0, 1.0};
  FloaterParams p;
  p.overlap = 1e-6;
  p.have_box = true;
  p.xlo = 0.0;
  p.ylo = 0.0;
  p.xhi = 10.0;
  p.yhi = 10.0;
  std::vector<char> grow = {1, 0, 0};
  FloaterResult res = grow_floaters(3, x.data(), y.data(), r.data(), grow, p, Box2D());
  EXPECT_EQ(res.grown, 1);
  const double rho = 0.5 * (10.2 - std::sqrt(10.2 * 10.2 - 4 * 9.61));
  EXPECT_NEAR(r[0], rho + 1e-6, 1e-7);
  EXPECT_NEAR(x[0], rho, 1e-7);
  EXPECT_NEAR(y[0], rho, 1e-7);
  // without the box the corner disk has two neighbours and an open cage: left as it is
  std::vector<double> x2 = {1.0, 3.1, 1.0}, y2 = {1.0, 1.0, 3.1}, r2 = {1.0, 1.0, 1.0};
  p.have_box = false;
  res = grow_floaters(3, x2.data(), y2.data(), r2.data(), grow, p, Box2D());
  EXPECT_EQ(res.floaters, 1);
  EXPECT_EQ(res.left, 1);
  EXPECT_EQ(r2[0], 1.0);
}

TEST(Floaters, NoNeighbourPressedHarderThanTheOverlap)
{
  // a random jammed-like cloud: every grown floater overlaps each neighbour by at most the
  // set overlap of one of the two (what keeps the stress where it was), and after a second
  // call (a later floater may move off an earlier one) each has 3 contacts or more
  std::vector<double> x, y, r;
  uint64_t s = 12345;
  auto u = [&]() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double) (s >> 11) / 9007199254740992.0;
  };
  // disks on a perturbed lattice, slightly shrunk: most have no contact at all
  for (int j = 0; j < 12; j++)
    for (int i = 0; i < 12; i++) {
      x.push_back(2.0 * i + 0.3 * (u() - 0.5) + (j % 2));
      y.push_back(1.732 * j + 0.3 * (u() - 0.5));
      r.push_back(0.8 + 0.15 * u());
    }
  const int n = (int) x.size();
  std::vector<double> r0 = r;
  FloaterParams p;
  p.overlap = 1e-4;
  p.max_growth = 0.5;
  std::vector<char> grow(n, 0);
  // the inner disks grow (the rim stays as it is: an open cage)
  for (int j = 2; j < 10; j++)
    for (int i = 2; i < 10; i++) grow[j * 12 + i] = 1;
  const FloaterResult res = grow_floaters(n, x.data(), y.data(), r.data(), grow, p, Box2D());
  EXPECT_GT(res.grown, 30);
  grow_floaters(n, x.data(), y.data(), r.data(), grow, p, Box2D());
  int checked = 0;
  for (int a = 0; a < n; a++) {
    if (r[a] == r0[a]) continue;
    int contacts = 0;
    for (int b = 0; b < n; b++) {
      if (b == a) continue;
      const double g = std::hypot(x[a] - x[b], y[a] - y[b]) - r[a] - r[b];
      EXPECT_GE(g, -p.overlap * std::max(r[a], r[b]) * (1 + 1e-6) - 1e-12) << a << " " << b;
      contacts += g <= 0.0;
    }
    EXPECT_GE(contacts, 3) << a;
    checked++;
  }
  EXPECT_GT(checked, 30);
  // the same call again finds no floater among the grown ones
  std::vector<char> again(n, 0);
  for (int a = 0; a < n; a++) again[a] = r[a] != r0[a];
  EXPECT_EQ(count_floaters(n, x.data(), y.data(), r.data(), again, p, Box2D()), 0);
}
