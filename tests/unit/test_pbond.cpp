// GoogleTest of the LAMMPS-free parallel-bond kernel (physics/pbond.h)
// Expected values are the closed forms of doc/physics.md section 3 (Potyondy & Cundall 2004).
#include "physics/pbond.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace ROCKDEM;

namespace {
PBondParams granite()
{
  PBondParams p;
  p.emod = 20e9;
  p.kratio = 2.5;
  p.lambda = 1.0;
  p.thick = 1.0;
  return p;
}

// a bond with awkward numbers: unequal radii, lambda != 1, t != 1, beta != 1, phi != 0
PBondParams odd_params()
{
  PBondParams p;
  p.emod = 37e9;
  p.kratio = 1.7;
  p.lambda = 0.6;
  p.thick = 0.02;
  p.beta = 0.4;
  p.tanphi = std::tan(35.0 * M_PI / 180.0);
  return p;
}

constexpr double R1 = 1.3e-3, R2 = 0.9e-3;    // R2 is the smaller one

// |a - b| <= rel |b|
::testing::AssertionResult RelNear(double a, double b, double rel)
{
  if (std::fabs(a - b) <= rel * std::fabs(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
      << a << " vs " << b << " (rel diff " << std::fabs(a - b) / std::fabs(b) << " > " << rel << ")";
}
}    // namespace

/* ------------------------------------------------------------------ geometry */

TEST(PBondGeometry, AreaInertiaStiffness)
{
  PBondParams p = granite();
  p.lambda = 0.8;
  const PBondGeom g = pbond_geometry(p, 1.0e-3, 1.5e-3);
  EXPECT_DOUBLE_EQ(g.rbar, 0.8e-3);
  EXPECT_DOUBLE_EQ(g.area, 2.0 * 0.8e-3);
  EXPECT_NEAR(g.inertia, 2.0 / 3.0 * 0.512e-9, 1e-24);
  EXPECT_DOUBLE_EQ(g.kn, 20e9 / 2.5e-3);
  EXPECT_DOUBLE_EQ(g.ks, g.kn / 2.5);
}

TEST(PBondGeometry, UnequalRadiiLambdaThickness)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double rbar = 0.6 * 0.9e-3;    // lambda * min(R1, R2)
  EXPECT_DOUBLE_EQ(g.rbar, rbar);
  EXPECT_DOUBLE_EQ(g.area, 2.0 * rbar * 0.02);
  EXPECT_TRUE(RelNear(g.inertia, 2.0 / 3.0 * rbar * rbar * rbar * 0.02, 1e-14));
  EXPECT_DOUBLE_EQ(g.kn, 37e9 / (1.3e-3 + 0.9e-3));
  EXPECT_DOUBLE_EQ(g.ks, 37e9 / 2.2e-3 / 1.7);
}

TEST(PBondGeometry, SymmetricInTheTwoRadii)
{
  const PBondParams p = odd_params();
  const PBondGeom a = pbond_geometry(p, R1, R2);
  const PBondGeom b = pbond_geometry(p, R2, R1);
  EXPECT_EQ(a.rbar, b.rbar);
  EXPECT_EQ(a.area, b.area);
  EXPECT_EQ(a.inertia, b.inertia);
  EXPECT_EQ(a.kn, b.kn);
  EXPECT_EQ(a.ks, b.ks);
}

TEST(PBondGeometry, LambdaScalesRadiusAreaAndInertiaButNotStiffness)
{
  PBondParams p = odd_params();
  p.lambda = 1.0;
  const PBondGeom g1 = pbond_geometry(p, R1, R2);
  p.lambda = 0.5;
  const PBondGeom gh = pbond_geometry(p, R1, R2);
  EXPECT_DOUBLE_EQ(gh.rbar, 0.5 * g1.rbar);
  EXPECT_DOUBLE_EQ(gh.area, 0.5 * g1.area);
  EXPECT_DOUBLE_EQ(gh.inertia, 0.125 * g1.inertia);
  EXPECT_EQ(gh.kn, g1.kn);    // kn = Ec / (R1 + R2): independent of lambda
  EXPECT_EQ(gh.ks, g1.ks);
}

TEST(PBondGeometry, InfiniteStiffnessRatioGivesNoShearStiffness)
{
  PBondParams p = odd_params();
  p.kratio = std::numeric_limits<double>::infinity();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  EXPECT_EQ(g.ks, 0.0);
  EXPECT_GT(g.kn, 0.0);
}

/* ------------------------------------------------------------------ forces */

TEST(PBondForce, NormalForceTensionPositive)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double d0 = R1 + R2 + 1e-7;
  EXPECT_EQ(pbond_normal_force(g, d0, d0), 0.0);    // created carrying zero force
  const double delta = 3.0e-8;
  EXPECT_TRUE(RelNear(pbond_normal_force(g, d0, d0 + delta), g.kn * g.area * delta, 1e-6));
  EXPECT_GT(pbond_normal_force(g, d0, d0 + delta), 0.0);    // stretched: tension, positive
  EXPECT_LT(pbond_normal_force(g, d0, d0 - delta), 0.0);    // compressed: negative
  EXPECT_TRUE(RelNear(-pbond_normal_force(g, d0, d0 - delta), pbond_normal_force(g, d0, d0 + delta), 1e-9));
  // closed form with the explicit constants: kn A delta = Ec/(R1+R2) * 2 lambda min(R) t * delta
  const double fn = 37e9 / 2.2e-3 * 2.0 * 0.6 * 0.9e-3 * 0.02 * delta;
  EXPECT_TRUE(RelNear(pbond_normal_force(g, d0, d0 + delta), fn, 1e-6));
}

TEST(PBondForce, DefaultStateIsZero)
{
  const PBondState s;
  EXPECT_EQ(s.d0, 0.0);
  EXPECT_EQ(s.fs, 0.0);
  EXPECT_EQ(s.m, 0.0);
}

TEST(PBondForce, ShearAndMomentAfterSequenceOfIncrements)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const std::vector<double> dus = {1.0e-9, -2.5e-10, 4.0e-10, 7.0e-10, -1.2e-9, 3.3e-10};
  const std::vector<double> dth = {2.0e-7, 5.0e-8, -9.0e-8, 1.1e-7, -4.0e-8, 6.0e-8};
  PBondState s;
  double sus = 0.0, sth = 0.0;
  for (size_t i = 0; i < dus.size(); i++) {
    pbond_increment(s, g, dus[i], dth[i]);
    sus += dus[i];
    sth += dth[i];
    // after every step: Fs = -ks A sum(dUs), M = -kn I sum(dtheta)
    EXPECT_NEAR(s.fs, -g.ks * g.area * sus, 1e-12 * g.ks * g.area * 2e-9);
    EXPECT_NEAR(s.m, -g.kn * g.inertia * sth, 1e-12 * g.kn * g.inertia * 4e-7);
  }
  // explicit numbers: sum dus = 9.8e-10, sum dtheta = 2.9e-7
  EXPECT_TRUE(RelNear(s.fs, -g.ks * g.area * 9.8e-10, 1e-10));
  EXPECT_TRUE(RelNear(s.m, -g.kn * g.inertia * 2.9e-7, 1e-10));
  EXPECT_LT(s.fs, 0.0);    // positive net shear displacement of disk 2 along t: Fs opposes it
  EXPECT_LT(s.m, 0.0);     // positive net relative rotation: moment on disk 2 opposes it
  EXPECT_EQ(s.d0, 0.0);    // increments do not touch d0
}

TEST(PBondForce, IncrementSignsAndIndependence)
{
  const PBondParams p = granite();
  const PBondGeom g = pbond_geometry(p, 1e-3, 1e-3);
  PBondState s;
  pbond_increment(s, g, 1e-9, 0.0);    // pure shear: no moment
  EXPECT_DOUBLE_EQ(s.fs, -g.ks * g.area * 1e-9);
  EXPECT_EQ(s.m, 0.0);
  PBondState r;
  pbond_increment(r, g, 0.0, -1e-6);    // pure rotation: no shear force; negative dtheta -> M > 0
  EXPECT_EQ(r.fs, 0.0);
  EXPECT_DOUBLE_EQ(r.m, g.kn * g.inertia * 1e-6);
  // going back and forth returns to zero
  pbond_increment(s, g, -1e-9, 0.0);
  EXPECT_NEAR(s.fs, 0.0, 1e-20 * g.ks * g.area);
}

TEST(PBondForce, IncrementsStartFromCarriedState)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  PBondState s;
  s.fs = 12.5;
  s.m = -0.75;
  pbond_increment(s, g, 2e-10, -3e-8);
  EXPECT_DOUBLE_EQ(s.fs, 12.5 - g.ks * g.area * 2e-10);
  EXPECT_DOUBLE_EQ(s.m, -0.75 + g.kn * g.inertia * 3e-8);
}

TEST(PBondForce, ElasticMomentIsKnITheta)
{
  // spec closed-form check: M = kn I theta (here theta imposed in 100 equal steps)
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  PBondState s;
  const double theta = 1e-5;
  for (int i = 0; i < 100; i++) pbond_increment(s, g, 0.0, theta / 100);
  EXPECT_TRUE(RelNear(std::fabs(s.m), g.kn * g.inertia * theta, 1e-12));
}

/* ------------------------------------------------------------------ stresses */

TEST(PBondStress, SigmaAndTauClosedForm)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double fn = 150.0, m = 0.02, fs = -80.0;
  EXPECT_TRUE(RelNear(pbond_sigma(g, p.beta, fn, m), fn / g.area + p.beta * m * g.rbar / g.inertia, 1e-14));
  EXPECT_TRUE(RelNear(pbond_tau(g, fs), 80.0 / g.area, 1e-14));
  EXPECT_GT(pbond_tau(g, fs), 0.0);    // |Fs|
}

TEST(PBondStress, TwoDimensionalForm)
{
  // sigma = Fn/(2 Rbar t) + 1.5 beta |M| / (Rbar^2 t)
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double rbar = 0.6 * 0.9e-3, t = 0.02, beta = 0.4;
  for (double fn : {-300.0, 0.0, 120.0}) {
    for (double m : {-0.05, 0.0, 0.03}) {
      const double expect = fn / (2.0 * rbar * t) + 1.5 * beta * std::fabs(m) / (rbar * rbar * t);
      EXPECT_NEAR(pbond_sigma(g, p.beta, fn, m), expect, 1e-12 * (std::fabs(expect) + 1.0))
          << "fn=" << fn << " m=" << m;
    }
  }
  // tau = |Fs| / (2 Rbar t)
  EXPECT_TRUE(RelNear(pbond_tau(g, 55.0), 55.0 / (2.0 * rbar * t), 1e-14));
}

TEST(PBondStress, MomentSignDoesNotMatterCompressionLowersSigma)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  EXPECT_DOUBLE_EQ(pbond_sigma(g, p.beta, 10.0, 0.01), pbond_sigma(g, p.beta, 10.0, -0.01));
  EXPECT_LT(pbond_sigma(g, p.beta, -10.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(pbond_sigma(g, 0.0, 10.0, 123.0), 10.0 / g.area);    // beta = 0: no moment term
  EXPECT_DOUBLE_EQ(pbond_tau(g, 7.0), pbond_tau(g, -7.0));
}

/* ------------------------------------------------------------------ failure */

namespace {
// geometry where the area is a power of two so that Fn/A is exact: rbar = 0.5*0.5 = 0.25, A = 0.5
PBondParams exact_params()
{
  PBondParams p;
  p.emod = 1e9;
  p.kratio = 2.0;
  p.lambda = 0.5;
  p.thick = 1.0;
  p.beta = 1.0;
  p.tanphi = 0.0;
  return p;
}
}    // namespace

TEST(PBondFailure, TensionExactlyAtThresholdBreaks)
{
  const PBondParams p = exact_params();
  const PBondGeom g = pbond_geometry(p, 0.5, 0.7);
  ASSERT_EQ(g.area, 0.5);
  const double sigc = 6.8e6, tauc = 25e6;
  const double fn = sigc * g.area;    // exact in binary
  ASSERT_EQ(fn / g.area, sigc);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, 0.0, 0.0), Failure::tension);    // sigma == sigma_c
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, std::nextafter(fn, 0.0), 0.0, 0.0), Failure::none);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 2.0 * fn, 0.0, 0.0), Failure::tension);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, -10.0 * fn, 0.0, 0.0), Failure::none);    // compression never
}

TEST(PBondFailure, PureTensionClosedForm)
{
  // breaks at Fn = sigma_c 2 Rbar t (general geometry, relative margin 1e-9)
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double fnc = sigc * 2.0 * (0.6 * 0.9e-3) * 0.02;
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fnc * (1 + 1e-9), 0.0, 0.0), Failure::tension);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fnc * (1 - 1e-9), 0.0, 0.0), Failure::none);
}

TEST(PBondFailure, ShearExactlyAtThresholdBothSigns)
{
  const PBondParams p = exact_params();
  const PBondGeom g = pbond_geometry(p, 0.5, 0.7);
  const double sigc = 6.8e6, tauc = 25e6;
  const double fs = tauc * g.area;    // exact
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, fs, 0.0), Failure::shear);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, -fs, 0.0), Failure::shear);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, std::nextafter(fs, 0.0), 0.0), Failure::none);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, -std::nextafter(fs, 0.0), 0.0), Failure::none);
}

TEST(PBondFailure, PureShearClosedForm)
{
  PBondParams p = odd_params();
  p.tanphi = 0.0;
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double fsc = tauc * 2.0 * (0.6 * 0.9e-3) * 0.02;
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, fsc * (1 + 1e-9), 0.0), Failure::shear);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, -fsc * (1 + 1e-9), 0.0), Failure::shear);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, fsc * (1 - 1e-9), 0.0), Failure::none);
}

TEST(PBondFailure, TensionWinsWhenBothExceed)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double fn = 2.0 * sigc * g.area, fs = 3.0 * tauc * g.area;
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, fs, 0.0), Failure::tension);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, -fs, 0.0), Failure::tension);
  // and when the tension comes from the moment
  const double m = 2.0 * sigc * g.inertia / (p.beta * g.rbar);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, fs, m), Failure::tension);
}

TEST(PBondFailure, PureBendingClosedForm)
{
  // breaks at |M| = (2/3) sigma_c Rbar^2 t / beta
  const PBondParams p = odd_params();    // beta = 0.4
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double rbar = 0.6 * 0.9e-3, t = 0.02;
  const double mc = 2.0 / 3.0 * sigc * rbar * rbar * t / 0.4;
  for (double sgn : {1.0, -1.0}) {
    EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, 0.0, sgn * mc * (1 + 1e-9)), Failure::tension);
    EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, 0.0, sgn * mc * (1 - 1e-9)), Failure::none);
  }
  // beta = 1 version
  PBondParams q = p;
  q.beta = 1.0;
  const double mc1 = 2.0 / 3.0 * sigc * rbar * rbar * t;
  EXPECT_EQ(pbond_failure(g, q, sigc, tauc, 0.0, 0.0, mc1 * (1 + 1e-9)), Failure::tension);
  EXPECT_EQ(pbond_failure(g, q, sigc, tauc, 0.0, 0.0, mc1 * (1 - 1e-9)), Failure::none);
}

TEST(PBondFailure, CombinedTensionAndBendingAddUp)
{
  // half the strength from Fn, half from M: exactly at threshold (within 1e-9)
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double fn = 0.5 * sigc * g.area;
  const double m = 0.5 * sigc * g.inertia / (p.beta * g.rbar);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, 0.0, m * (1 + 1e-8)), Failure::tension);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, 0.0, m * (1 - 1e-8)), Failure::none);
  // compression offsets bending: -0.5 sigc from Fn with 1.4 sigc from M is 0.9 sigc: no failure
  const double m14 = 1.4 * sigc * g.inertia / (p.beta * g.rbar);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, -fn, 0.0, m14), Failure::none);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, 0.0, m14), Failure::tension);
}

TEST(PBondFailure, BetaZeroIgnoresMoment)
{
  PBondParams p = odd_params();
  p.beta = 0.0;
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double huge_m = 1e6 * sigc * g.inertia / g.rbar;
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, 0.0, huge_m), Failure::none);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 0.0, 0.0, -huge_m), Failure::none);
  // but tension from Fn still counts
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, 1.01 * sigc * g.area, 0.0, huge_m), Failure::tension);
}

TEST(PBondFailure, MohrCoulombCompressionRaisesShearStrength)
{
  PBondParams p = odd_params();
  const double phi = 35.0 * M_PI / 180.0;
  p.tanphi = std::tan(phi);
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double savg = -10e6;    // compression
  const double fn = savg * g.area;
  const double strength = tauc + 10e6 * std::tan(phi);    // tau_c + |sigma_avg| tan(phi)
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, strength * (1 - 1e-9) * g.area, 0.0), Failure::none);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, strength * (1 + 1e-9) * g.area, 0.0), Failure::shear);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, -strength * (1 + 1e-9) * g.area, 0.0), Failure::shear);
  // a shear stress above tau_c but below the raised strength survives only thanks to phi
  const double fs = 1.1 * tauc * g.area;
  ASSERT_LT(1.1 * tauc, strength);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, fs, 0.0), Failure::none);
  PBondParams p0 = p;
  p0.tanphi = 0.0;
  EXPECT_EQ(pbond_failure(g, p0, sigc, tauc, fn, fs, 0.0), Failure::shear);
  // phi = 0: compression does not help
  EXPECT_EQ(pbond_failure(g, p0, sigc, tauc, fn, tauc * (1 + 1e-9) * g.area, 0.0), Failure::shear);
}

TEST(PBondFailure, MohrCoulombTensionLowersShearStrength)
{
  // documented formula tau_c - sigma_avg tan(phi) with sigma_avg tension positive
  PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double savg = 4e6;    // tension below sigma_c
  const double strength = tauc - savg * p.tanphi;
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, savg * g.area, strength * (1 + 1e-9) * g.area, 0.0),
            Failure::shear);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, savg * g.area, strength * (1 - 1e-9) * g.area, 0.0),
            Failure::none);
}

TEST(PBondFailure, MomentDoesNotEnterMohrCoulombAverageStress)
{
  // sigma_avg = Fn/A only; a moment below the tensile limit leaves the shear strength unchanged
  PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double sigc = 6.8e6, tauc = 25e6;
  const double fn = -5e6 * g.area;
  const double m = 0.5 * sigc * g.inertia / (p.beta * g.rbar);    // bending term 0.5 sigc
  const double strength = tauc + 5e6 * p.tanphi;
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, strength * (1 - 1e-9) * g.area, m), Failure::none);
  EXPECT_EQ(pbond_failure(g, p, sigc, tauc, fn, strength * (1 + 1e-9) * g.area, m), Failure::shear);
}

TEST(PBondFailure, FailureEnumValuesMatchCrackLogModes)
{
  // crack file: mode 1 = tension, 2 = shear
  EXPECT_EQ(static_cast<int>(Failure::none), 0);
  EXPECT_EQ(static_cast<int>(Failure::tension), 1);
  EXPECT_EQ(static_cast<int>(Failure::shear), 2);
}

/* ------------------------------------------------------------------ energy */

TEST(PBondEnergy, ClosedForm)
{
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double fn = 40.0, fs = -25.0, m = 0.003;
  const double e = 0.5 * fn * fn / (g.kn * g.area) + 0.5 * fs * fs / (g.ks * g.area) +
      0.5 * m * m / (g.kn * g.inertia);
  EXPECT_TRUE(RelNear(pbond_energy(g, fn, fs, m), e, 1e-13));
  EXPECT_EQ(pbond_energy(g, 0.0, 0.0, 0.0), 0.0);
  // even in each argument
  EXPECT_DOUBLE_EQ(pbond_energy(g, -fn, -fs, -m), pbond_energy(g, fn, fs, m));
}

TEST(PBondEnergy, EqualsWorkOfTheSprings)
{
  // E = 1/2 kn A delta^2 + 1/2 ks A us^2 + 1/2 kn I theta^2 for a bond loaded from rest
  const PBondParams p = odd_params();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double d0 = R1 + R2, delta = 2e-8, us = 5e-9, theta = 3e-6;
  PBondState s;
  for (int i = 0; i < 10; i++) pbond_increment(s, g, us / 10, theta / 10);
  const double fn = pbond_normal_force(g, d0, d0 + delta);
  const double e = 0.5 * g.kn * g.area * delta * delta + 0.5 * g.ks * g.area * us * us +
      0.5 * g.kn * g.inertia * theta * theta;
  EXPECT_TRUE(RelNear(pbond_energy(g, fn, s.fs, s.m), e, 1e-6));
}

TEST(PBondEnergy, NoShearTermWithoutShearStiffness)
{
  PBondParams p = odd_params();
  p.kratio = std::numeric_limits<double>::infinity();
  const PBondGeom g = pbond_geometry(p, R1, R2);
  const double e = pbond_energy(g, 40.0, 25.0, 0.0);
  EXPECT_TRUE(std::isfinite(e));
  EXPECT_TRUE(RelNear(e, 0.5 * 40.0 * 40.0 / (g.kn * g.area), 1e-14));
}

/* ------------------------------------------------------------------ crack angle */

TEST(CrackAngle, AxesAndDiagonalsAllQuadrants)
{
  EXPECT_NEAR(crack_angle_deg(1.0, 0.0), 90.0, 1e-12);     // n along +x: vertical crack
  EXPECT_NEAR(crack_angle_deg(0.0, 1.0), 0.0, 1e-12);      // n along +y: 180 folded to 0
  EXPECT_NEAR(crack_angle_deg(-1.0, 0.0), 90.0, 1e-12);    // n along -x
  EXPECT_NEAR(crack_angle_deg(0.0, -1.0), 0.0, 1e-12);     // n along -y
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(crack_angle_deg(h, h), 135.0, 1e-12);        // quadrant I
  EXPECT_NEAR(crack_angle_deg(-h, h), 45.0, 1e-12);        // quadrant II
  EXPECT_NEAR(crack_angle_deg(-h, -h), 135.0, 1e-12);      // quadrant III
  EXPECT_NEAR(crack_angle_deg(h, -h), 45.0, 1e-12);        // quadrant IV
  // 30 deg normals in each quadrant
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  EXPECT_NEAR(crack_angle_deg(c, s), 120.0, 1e-10);
  EXPECT_NEAR(crack_angle_deg(-c, s), 60.0, 1e-10);       // n at 150
  EXPECT_NEAR(crack_angle_deg(-c, -s), 120.0, 1e-10);     // n at 210
  EXPECT_NEAR(crack_angle_deg(c, -s), 60.0, 1e-10);       // n at 330
}

TEST(CrackAngle, ExactZeroOnYAxis)
{
  // +y must give exactly 0 (not 180) and -y exactly 0
  const double a = crack_angle_deg(0.0, 1.0);
  const double b = crack_angle_deg(0.0, -1.0);
  EXPECT_GE(a, 0.0);
  EXPECT_LT(a, 180.0);
  EXPECT_GE(b, 0.0);
  EXPECT_LT(b, 180.0);
  EXPECT_NEAR(a, 0.0, 1e-12);
  EXPECT_NEAR(b, 0.0, 1e-12);
}

TEST(CrackAngle, EdgeCasesStayInHalfOpenRange)
{
  // values that round to +-180 before folding; signed zeros
  const double tiny = 1e-300;
  for (double nx : {tiny, -tiny, 0.0, -0.0}) {
    for (double ny : {1.0, -1.0}) {
      const double a = crack_angle_deg(nx, ny);
      EXPECT_GE(a, 0.0) << nx << " " << ny;
      EXPECT_LT(a, 180.0) << nx << " " << ny;
      EXPECT_NEAR(std::min(a, 180.0 - a), 0.0, 1e-9) << nx << " " << ny;
    }
  }
  for (double ny : {0.0, -0.0, tiny, -tiny}) {
    for (double nx : {1.0, -1.0}) {
      const double a = crack_angle_deg(nx, ny);
      EXPECT_NEAR(a, 90.0, 1e-9) << nx << " " << ny;
    }
  }
}

TEST(CrackAngle, SweepFoldsAndIsPerpendicularToNormal)
{
  for (int i = -3600; i <= 3600; i += 7) {
    const double th = i * 0.1;    // degrees, -360 .. 360
    const double nx = std::cos(th * M_PI / 180), ny = std::sin(th * M_PI / 180);
    const double a = crack_angle_deg(nx, ny);
    ASSERT_GE(a, 0.0) << th;
    ASSERT_LT(a, 180.0) << th;
    // expected: (th + 90) mod 180 in [0,180), compared modulo 180
    double e = std::fmod(th + 90.0, 180.0);
    if (e < 0) e += 180.0;
    double diff = std::fabs(a - e);
    diff = std::min(diff, 180.0 - diff);
    EXPECT_NEAR(diff, 0.0, 1e-9) << th;
    // the crack direction is perpendicular to n
    const double cx = std::cos(a * M_PI / 180), cy = std::sin(a * M_PI / 180);
    EXPECT_NEAR(cx * nx + cy * ny, 0.0, 1e-9) << th;
    // n and -n give the same crack
    const double b = crack_angle_deg(-nx, -ny);
    double d2 = std::fabs(a - b);
    d2 = std::min(d2, 180.0 - d2);
    EXPECT_NEAR(d2, 0.0, 1e-9) << th;
  }
}

TEST(CrackAngle, UnnormalisedNormalGivesSameAngle)
{
  EXPECT_NEAR(crack_angle_deg(3e-3, 4e-3), crack_angle_deg(0.6, 0.8), 1e-12);
  EXPECT_NEAR(crack_angle_deg(-250.0, 10.0), crack_angle_deg(-25.0, 1.0), 1e-12);
}
