// GoogleTest of the polyline-wall kernels (physics/wall.h)
#include "physics/wall.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ROCKDEM;

namespace {
// an L: (0,1) -> (0,0) -> (2,0)
const double LX[3] = {0.0, 0.0, 2.0};
const double LY[3] = {1.0, 0.0, 0.0};
}    // namespace

TEST(WallTouch, SegmentInterior)
{
  WallTouch t[4];
  const int n = polyline_touches(LX, LY, 3, 1.0, 0.3, 0.5, t, 4);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(t[0].feature, 3);    // interior of segment 1
  EXPECT_DOUBLE_EQ(t[0].dist, 0.3);
  EXPECT_DOUBLE_EQ(t[0].nx, 0.0);
  EXPECT_DOUBLE_EQ(t[0].ny, 1.0);
}

TEST(WallTouch, NoContactBeyondRadius)
{
  WallTouch t[4];
  EXPECT_EQ(polyline_touches(LX, LY, 3, 1.0, 0.6, 0.5, t, 4), 0);
}

TEST(WallTouch, ConcaveCornerTouchesBothSegments)
{
  WallTouch t[4];
  const int n = polyline_touches(LX, LY, 3, 0.3, 0.4, 0.5, t, 4);
  ASSERT_EQ(n, 2);    // inside the corner: one contact per segment, no vertex contact
  EXPECT_EQ(t[0].feature, 1);
  EXPECT_EQ(t[1].feature, 3);
}

TEST(WallTouch, ConvexCornerGivesOneVertexContact)
{
  WallTouch t[4];
  const int n = polyline_touches(LX, LY, 3, -0.2, -0.2, 0.5, t, 4);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(t[0].feature, 2);    // vertex 1
  EXPECT_NEAR(t[0].dist, std::sqrt(0.08), 1e-15);
  EXPECT_NEAR(t[0].nx, -std::sqrt(0.5), 1e-15);
}

TEST(WallTouch, OpenEndCap)
{
  WallTouch t[4];
  const int n = polyline_touches(LX, LY, 3, 2.3, 0.0, 0.5, t, 4);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(t[0].feature, 4);    // end vertex 2
  EXPECT_DOUBLE_EQ(t[0].nx, 1.0);
}

TEST(WallTouch, RollingOverConvexVertexIsContinuous)
{
  // a straight wall bent down by 30 degrees at x = 1; a disk rides over the outside
  const double ang = M_PI / 6;
  const double X[3] = {0.0, 1.0, 1.0 + std::cos(ang)};
  const double Y[3] = {0.0, 0.0, -std::sin(ang)};
  const double r = 0.2, h = 0.15;
  WallTouch t[4];
  double last_nx = 0.0, last_d = h;
  int last_feature = 1;
  for (int k = 0; k <= 2000; k++) {
    // centre on the offset curve at distance h from the polyline
    const double s = 0.1 + 1.9 * k / 2000;
    double px, py;
    if (s <= 1.0) {
      px = s, py = h;
    } else {
      const double phi = std::min((s - 1.0) * 2.0, ang);
      px = 1.0 + h * std::sin(phi), py = h * std::cos(phi);
    }
    const int n = polyline_touches(X, Y, 3, px, py, r, t, 4);
    ASSERT_EQ(n, 1) << "one contact at every position, s = " << s;
    EXPECT_TRUE(features_adjacent(t[0].feature, last_feature));
    EXPECT_NEAR(t[0].dist, h, 1e-12);
    EXPECT_LT(std::fabs(t[0].nx - last_nx), 0.01);
    last_nx = t[0].nx;
    last_d = t[0].dist;
    last_feature = t[0].feature;
  }
  (void) last_d;
}

TEST(WallServo, ProportionalAndCapped)
{
  // G = alpha A / (kn_sum dt)
  const double u = servo_speed(2.0e6, 1.0e6, 0.5, 0.06, 3.0e9, 3, 1.0e9, 1e-7, 1000.0);
  EXPECT_NEAR(u, 0.5 * 0.06 / (3.0e9 * 1e-7) * 1.0e6, 1e-9);
  EXPECT_DOUBLE_EQ(servo_speed(2.0e6, 1.0e6, 0.5, 0.06, 3.0e9, 3, 1.0e9, 1e-7, 0.01), 0.01);
  EXPECT_DOUBLE_EQ(servo_speed(0.0, 1.0e6, 0.5, 0.06, 3.0e9, 3, 1.0e9, 1e-7, 0.01), -0.01);
  // no contact: one contact of kn_empty
  EXPECT_NEAR(servo_speed(1.0, 0.0, 0.5, 1.0, 0.0, 0, 2.0, 0.25, 100.0), 1.0, 1e-15);
}

TEST(WallTouch, NeighbouringSegmentInteriorsAreAdjacent)
{
  EXPECT_TRUE(features_adjacent(1, 3));     // segments 0 and 1 share vertex 1
  EXPECT_TRUE(features_adjacent(2, 3));
  EXPECT_FALSE(features_adjacent(2, 4));    // two vertices are not neighbours
  EXPECT_FALSE(features_adjacent(1, 5));
}

TEST(WallTouch, ShallowConcaveJointGivesOneContact)
{
  // a floor bent up by 1 degree at x = 1: a disk at the joint overlaps both segments
  const double a = M_PI / 180.0;
  const double X[3] = {0.0, 1.0, 1.0 + std::cos(a)};
  const double Y[3] = {0.0, 0.0, std::sin(a)};
  WallTouch t[4];
  const int n = polyline_touches(X, Y, 3, 1.0, 0.19, 0.2, t, 4);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(t[0].feature & 1, 1);
  EXPECT_LE(t[0].dist, 0.19);
}

TEST(WallTouch, RealCornerKeepsTwoContacts)
{
  const double a = M_PI / 4;    // 45 degree concave corner
  const double X[3] = {0.0, 1.0, 1.0 + std::cos(a)};
  const double Y[3] = {0.0, 0.0, std::sin(a)};
  WallTouch t[4];
  EXPECT_EQ(polyline_touches(X, Y, 3, 1.0, 0.15, 0.2, t, 4), 2);
}

// the box cull never drops a touching disk: random disks around random polylines
TEST(WallBox, CullKeepsEveryTouch)
{
  unsigned long long st = 12345;
  auto rnd = [&]() {
    st = st * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double) (st >> 11) / 9007199254740992.0;
  };
  int culled = 0, touching = 0;
  for (int trial = 0; trial < 200; trial++) {
    double xv[5], yv[5];
    const int n = 2 + trial % 4;
    for (int k = 0; k < n; k++) xv[k] = 4 * rnd() - 2, yv[k] = 4 * rnd() - 2;
    const WallBox b = wall_box(xv, yv, n);
    for (int d = 0; d < 200; d++) {
      const double x = 8 * rnd() - 4, y = 8 * rnd() - 4, r = 0.05 + rnd();
      WallTouch t[4];
      const int nt = polyline_touches(xv, yv, n, x, y, r, t, 4);
      if (nt > 0) touching++;
      if (b.apart(x, y, r)) {
        culled++;
        EXPECT_EQ(nt, 0) << "trial " << trial << " disk " << d;
      }
    }
  }
  EXPECT_GT(culled, 10000);
  EXPECT_GT(touching, 1000);
}
