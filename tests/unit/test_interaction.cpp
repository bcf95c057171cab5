// GoogleTest of the interaction-geometry kernel (physics/interaction.h), doc/physics.md
// sections 2 and 3: the contact point in the middle of the overlap or gap, the tangent, the
// lever arms, the shear velocity, and the agreement of the contact and bond roundings
#include "physics/interaction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ROCKDEM;

namespace {
DiskPair geometry(bool bond, double dx, double dy, double ri, double rj)
{
  const double r = std::sqrt(dx * dx + dy * dy);
  return bond ? bond_geometry(dx, dy, r, ri, rj) : contact_geometry(dx, dy, r, ri, rj);
}
}    // namespace

TEST(Interaction, ContactPointInTheMiddleOfTheOverlap)
{
  for (bool bond : {false, true}) {
    // radii 1 and 0.5 at distance 1.4: overlap 0.1, contact point 0.95 from i along x
    const DiskPair g = geometry(bond, 1.4, 0.0, 1.0, 0.5);
    EXPECT_DOUBLE_EQ(g.r, 1.4);
    EXPECT_DOUBLE_EQ(g.nx, 1.0);
    EXPECT_DOUBLE_EQ(g.ny, 0.0);
    EXPECT_NEAR(g.ai, 0.95, 1e-15);
    EXPECT_NEAR(g.aj, 0.45, 1e-15);
    EXPECT_NEAR(g.ai + g.aj, g.r, 1e-15);
    EXPECT_NEAR(g.cx(2.0), 2.95, 1e-15);
    EXPECT_NEAR(g.cy(-1.0), -1.0, 1e-15);
  }
}

TEST(Interaction, ContactPointInTheMiddleOfTheGap)
{
  // a stretched bond: radii 1 and 1 at distance 2.2, gap 0.2, contact point at 1.1 from both
  for (bool bond : {false, true}) {
    const DiskPair g = geometry(bond, 0.0, -2.2, 1.0, 1.0);
    EXPECT_NEAR(g.ai, 1.1, 1e-15);
    EXPECT_NEAR(g.aj, 1.1, 1e-15);
    EXPECT_DOUBLE_EQ(g.ny, -1.0);
    EXPECT_NEAR(g.cy(0.0), -1.1, 1e-15);
  }
}

TEST(Interaction, TangentIsTheNormalTurnedAnticlockwise)
{
  for (bool bond : {false, true}) {
    const DiskPair g = geometry(bond, 0.3, 0.4, 0.3, 0.25);
    EXPECT_NEAR(g.nx, 0.6, 1e-15);
    EXPECT_NEAR(g.ny, 0.8, 1e-15);
    EXPECT_EQ(g.tx, -g.ny);
    EXPECT_EQ(g.ty, g.nx);
    EXPECT_NEAR(g.nx * g.nx + g.ny * g.ny, 1.0, 1e-15);
  }
}

TEST(Interaction, ContactAndBondRoundingsAgreeToTheLastPlaces)
{
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> rad(0.2e-3, 0.6e-3), ang(0.0, 6.283185307179586),
      rel(-0.05, 0.05);
  for (int n = 0; n < 10000; n++) {
    const double ri = rad(gen), rj = rad(gen), t = ang(gen);
    const double r = (ri + rj) * (1.0 + rel(gen));
    const DiskPair c = geometry(false, r * std::cos(t), r * std::sin(t), ri, rj);
    const DiskPair b = geometry(true, r * std::cos(t), r * std::sin(t), ri, rj);
    EXPECT_NEAR(c.nx, b.nx, 4e-16);
    EXPECT_NEAR(c.ny, b.ny, 4e-16);
    EXPECT_NEAR(c.ai, b.ai, 4e-16 * ri);
    EXPECT_NEAR(c.aj, b.aj, 4e-16 * rj);
  }
}

TEST(Interaction, ShearVelocityOfRigidMotionIsZero)
{
  // a rigid rotation of the pair about i's centre at rate w: j moves at w x (r n), both spin w
  const double w = 3.0, ri = 1.0, rj = 0.5;
  const DiskPair g = geometry(false, 0.9, 1.2, ri, rj);
  const double vjx = -w * 1.2, vjy = w * 0.9;
  EXPECT_NEAR(shear_velocity(g, 0.0, 0.0, w, vjx, vjy, w), w * g.r - w * (g.ai + g.aj), 1e-14);
  EXPECT_NEAR(shear_velocity(g, 0.0, 0.0, w, vjx, vjy, w), 0.0, 1e-14);
  // a common translation is no shear either
  EXPECT_NEAR(shear_velocity(g, 2.0, -1.0, 0.0, 2.0, -1.0, 0.0), 0.0, 1e-15);
}

TEST(Interaction, ShearVelocityOfSpinAndSlide)
{
  const double ri = 1.0, rj = 0.5;
  const DiskPair g = geometry(false, 1.4, 0.0, ri, rj);
  // j slides along +t (= +y) at 2: shear velocity 2
  EXPECT_DOUBLE_EQ(shear_velocity(g, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0), 2.0);
  // i spins at +1: its surface at the contact point moves along +t at ai, so j lags by -ai
  EXPECT_NEAR(shear_velocity(g, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0), -0.95, 1e-15);
  // j spins at +1: its surface at the contact point moves along -t at aj
  EXPECT_NEAR(shear_velocity(g, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0), -0.45, 1e-15);
}

TEST(Interaction, DisksTouchStrictly)
{
  EXPECT_TRUE(disks_touch(1.49 * 1.49, 1.0, 0.5));
  EXPECT_FALSE(disks_touch(1.5 * 1.5, 1.0, 0.5));    // just touching: no force, no contact
  EXPECT_FALSE(disks_touch(1.51 * 1.51, 1.0, 0.5));
}

TEST(Interaction, WallPoint)
{
  const WallPoint w = wall_point(1.0, 0.9);
  EXPECT_NEAR(w.overlap, 0.1, 1e-15);
  EXPECT_NEAR(w.a, 0.95, 1e-15);
  EXPECT_LT(wall_point(1.0, 1.2).overlap, 0.0);    // apart
}
