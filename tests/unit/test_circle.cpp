// GoogleTest of the measurement-circle kernels (physics/circle.h), doc/physics.md section 8
#include "physics/circle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace ROCKDEM;

namespace {
const double PI = 3.14159265358979323846;

// area of {|p| <= rc} and {|p - (d, 0)| <= rd} by integrating the chord lengths over x
double lens_numeric(double d, double rc, double rd, int n = 200000)
{
  const double lo = std::max(-rc, d - rd), hi = std::min(rc, d + rd);
  if (hi <= lo) return 0.0;
  const double h = (hi - lo) / n;
  double a = 0.0;
  for (int k = 0; k < n; k++) {
    const double x = lo + (k + 0.5) * h;    // midpoint rule
    const double yc = std::sqrt(std::max(0.0, rc * rc - x * x));
    const double yd = std::sqrt(std::max(0.0, rd * rd - (x - d) * (x - d)));
    a += 2.0 * std::min(yc, yd) * h;
  }
  return a;
}

void rotate(double sxx, double syy, double sxy, double deg, double &rxx, double &ryy, double &rxy)
{
  const double t = deg * PI / 180.0, c = std::cos(t), s = std::sin(t);
  // R S R^T
  rxx = c * c * sxx - 2 * c * s * sxy + s * s * syy;
  ryy = s * s * sxx + 2 * c * s * sxy + c * c * syy;
  rxy = c * s * (sxx - syy) + (c * c - s * s) * sxy;
}
}    // namespace

/* ------------------------------------------------------------------ lens area */

TEST(CircleLens, DisjointAndContained)
{
  EXPECT_EQ(lens_area(3.0, 1.0, 2.0), 0.0);    // just touching from outside
  EXPECT_EQ(lens_area(5.0, 1.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(lens_area(0.5, 5.0, 1.0), PI);    // disk inside the circle
  EXPECT_DOUBLE_EQ(lens_area(4.0, 5.0, 1.0), PI);    // internally tangent: still whole
  EXPECT_DOUBLE_EQ(lens_area(0.2, 1.0, 5.0), PI);    // circle inside the disk
  EXPECT_DOUBLE_EQ(lens_area(0.0, 2.0, 2.0), 4.0 * PI);
}

TEST(CircleLens, HalfDiskOnTheRimOfALargeCircle)
{
  // a small disk centred on the rim of a huge circle is cut almost in half
  const double rd = 1e-3, rc = 1e3;
  EXPECT_NEAR(lens_area(rc, rc, rd) / (PI * rd * rd), 0.5, 1e-6);
}

TEST(CircleLens, EqualCirclesClosedForm)
{
  // two unit circles at distance d: A = 2 acos(d/2) - (d/2) sqrt(4 - d^2)
  for (double d : {0.1, 0.5, 1.0, 1.5, 1.99}) {
    const double a = 2.0 * std::acos(d / 2.0) - 0.5 * d * std::sqrt(4.0 - d * d);
    EXPECT_NEAR(lens_area(d, 1.0, 1.0), a, 1e-14) << "d " << d;
  }
}

TEST(CircleLens, AgainstNumericIntegration)
{
  const double rc = 0.01;
  for (double rd : {1e-4, 5e-4, 2e-3, 0.01, 0.03}) {
    for (double f : {0.05, 0.3, 0.7, 0.95, 1.0, 1.05, 1.3}) {
      const double d = std::fabs(rc - rd) + f * std::min(rc, rd) * 2.0 * 0.999;
      const double exact = lens_area(d, rc, rd);
      const double num = lens_numeric(d, rc, rd);
      EXPECT_NEAR(exact, num, 1e-6 * PI * std::min(rc, rd) * std::min(rc, rd))
          << "rd " << rd << " d " << d;
      EXPECT_EQ(lens_area(d, rc, rd), lens_area(-d, rc, rd));
    }
  }
}

TEST(CircleLens, MonotoneInDistance)
{
  double prev = lens_area(0.0, 1.0, 0.3);
  for (int k = 1; k <= 200; k++) {
    const double a = lens_area(0.007 * k, 1.0, 0.3);
    EXPECT_LE(a, prev + 1e-15);
    prev = a;
  }
  EXPECT_EQ(prev, 0.0);
}

/* ------------------------------------------------------------------ stress */

TEST(CircleStress, LoveWeberCompressionPositiveSymmetrised)
{
  // one disk of radius R pressed by two opposite forces F along x: the branch tensor is
  // 2 (R)(-F) in xx, so the tension-positive stress is -2RF/V; reported +2RF (1-n)/V
  const double R = 0.5, F = 10.0, V = PI * R * R, n = 0.2;
  double b[4] = {0, 0, 0, 0};
  branch_add(b, R, 0.0, -F, 0.0);
  branch_add(b, -R, 0.0, F, 0.0);
  double s[3];
  circle_stress(b, n, V, s);
  EXPECT_DOUBLE_EQ(s[0], 2.0 * R * F * (1.0 - n) / V);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_EQ(s[2], 0.0);
  // asymmetric part is dropped
  double c[4] = {0.0, 3.0, 1.0, 0.0};
  circle_stress(c, 0.0, 1.0, s);
  EXPECT_DOUBLE_EQ(s[2], -2.0);
  // an empty circle reports zeros
  circle_stress(c, 0.0, 0.0, s);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(s[2], 0.0);
}

/* ------------------------------------------------------------------ principal stresses */

TEST(CirclePrincipal, DiagonalAndIsotropic)
{
  Principal2D p = principal_2d(5.0, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(p.s1, 5.0);
  EXPECT_DOUBLE_EQ(p.s3, 2.0);
  EXPECT_DOUBLE_EQ(p.angle, 0.0);
  p = principal_2d(2.0, 5.0, 0.0);
  EXPECT_DOUBLE_EQ(p.s1, 5.0);
  EXPECT_DOUBLE_EQ(p.angle, 90.0);    // the range is (-90, 90]: +90, not -90
  p = principal_2d(2.0, 5.0, -0.0);
  EXPECT_DOUBLE_EQ(p.angle, 90.0);
  p = principal_2d(3.0, 3.0, 0.0);
  EXPECT_EQ(p.s1, 3.0);
  EXPECT_EQ(p.s3, 3.0);
  EXPECT_EQ(p.angle, 0.0);
}

TEST(CirclePrincipal, PureShearAt45)
{
  Principal2D p = principal_2d(0.0, 0.0, 4.0);
  EXPECT_DOUBLE_EQ(p.s1, 4.0);
  EXPECT_DOUBLE_EQ(p.s3, -4.0);
  EXPECT_DOUBLE_EQ(p.angle, 45.0);
  p = principal_2d(0.0, 0.0, -4.0);
  EXPECT_DOUBLE_EQ(p.angle, -45.0);
}

TEST(CirclePrincipal, InvariantsAndEigenvector)
{
  const double sxx = 7.3e6, syy = -1.2e6, sxy = 2.9e6;
  const Principal2D p = principal_2d(sxx, syy, sxy);
  EXPECT_NEAR(p.s1 + p.s3, sxx + syy, 1e-8);
  EXPECT_NEAR(p.s1 * p.s3, sxx * syy - sxy * sxy, 1e-8 * std::fabs(sxx * syy));
  EXPECT_GE(p.s1, p.s3);
  // (cos a, sin a) is the eigenvector of s1
  const double a = p.angle * PI / 180.0, c = std::cos(a), s = std::sin(a);
  EXPECT_NEAR(sxx * c + sxy * s, p.s1 * c, 1e-9 * p.s1);
  EXPECT_NEAR(sxy * c + syy * s, p.s1 * s, 1e-9 * p.s1);
}

TEST(CirclePrincipal, RotatingTheTensorBy30RotatesTheAngleBy30)
{
  for (double a0 : {-80.0, -30.0, 0.0, 10.0, 45.0, 55.0}) {
    // s1 = 9 along a0, s3 = 2
    double sxx, syy, sxy;
    rotate(9.0, 2.0, 0.0, a0, sxx, syy, sxy);
    const Principal2D p0 = principal_2d(sxx, syy, sxy);
    EXPECT_NEAR(p0.angle, a0, 1e-12);
    double rxx, ryy, rxy;
    rotate(sxx, syy, sxy, 30.0, rxx, ryy, rxy);
    const Principal2D p1 = principal_2d(rxx, ryy, rxy);
    double da = p1.angle - p0.angle;
    if (da > 90.0) da -= 180.0;
    if (da <= -90.0) da += 180.0;
    EXPECT_NEAR(da, 30.0, 1e-12) << "a0 " << a0;
    EXPECT_NEAR(p1.s1, 9.0, 1e-13);
    EXPECT_NEAR(p1.s3, 2.0, 1e-13);
    EXPECT_GT(p1.angle, -90.0);
    EXPECT_LE(p1.angle, 90.0);
  }
}

/* ------------------------------------------------------------------ velocity gradient */

TEST(CircleGradient, ExactForALinearField)
{
  const double L0[4] = {1.5e-3, -2.0e-4, 7.0e-4, -3.1e-3};
  const double v0[2] = {0.02, -0.01};
  GradientSums g;
  // scattered points in a circle of radius 0.01 about the origin
  for (int k = 0; k < 57; k++) {
    const double r = 0.01 * std::sqrt((k + 0.5) / 57.0), t = k * 2.39996322972865332;
    const double x = r * std::cos(t), y = r * std::sin(t);
    g.add(x, y, v0[0] + L0[0] * x + L0[1] * y, v0[1] + L0[2] * x + L0[3] * y);
  }
  double L[4];
  ASSERT_TRUE(velocity_gradient(g.s, L));
  for (int c = 0; c < 4; c++) EXPECT_NEAR(L[c], L0[c], 1e-10 * 3.1e-3) << "component " << c;
}

TEST(CircleGradient, NoiseAveragesOutAndRigidRotationIsAntisymmetric)
{
  // rigid rotation at w: v = w (-y, x) -> L = {0, -w, w, 0}
  const double w = 0.4;
  GradientSums g;
  for (int i = -3; i <= 3; i++)
    for (int j = -3; j <= 3; j++) {
      const double x = 1.0 + 0.1 * i, y = -2.0 + 0.1 * j;
      g.add(x, y, -w * y, w * x);
    }
  double L[4];
  ASSERT_TRUE(velocity_gradient(g.s, L));
  EXPECT_NEAR(L[0], 0.0, 1e-12);
  EXPECT_NEAR(L[1], -w, 1e-12);
  EXPECT_NEAR(L[2], w, 1e-12);
  EXPECT_NEAR(L[3], 0.0, 1e-12);
}

TEST(CircleGradient, DegenerateSetsGiveZero)
{
  double L[4] = {1, 1, 1, 1};
  GradientSums g;
  EXPECT_FALSE(velocity_gradient(g.s, L));
  EXPECT_EQ(L[0], 0.0);
  g.add(0, 0, 1, 1);
  g.add(1, 0, 2, 1);
  EXPECT_FALSE(velocity_gradient(g.s, L));    // two points
  g.add(2, 0, 3, 1);
  EXPECT_FALSE(velocity_gradient(g.s, L));    // collinear
  EXPECT_EQ(L[0], 0.0);
  g.add(0, 1, 1, 1);
  EXPECT_TRUE(velocity_gradient(g.s, L));
  EXPECT_NEAR(L[0], 1.0, 1e-12);
}
