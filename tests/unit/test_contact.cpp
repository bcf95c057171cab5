// GoogleTest of the LAMMPS-free linear contact kernel (physics/contact.h), doc/physics.md section 2
#include "physics/contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace ROCKDEM;

/* ------------------------------------------------------------------ series rule */

TEST(ContactSeries, ClosedForm)
{
  EXPECT_DOUBLE_EQ(series(3.0, 6.0), 18.0 / 9.0);    // = 2
  EXPECT_DOUBLE_EQ(series(2e9, 5e9), 2e9 * 5e9 / 7e9);
  // 1/k = 1/k1 + 1/k2
  EXPECT_NEAR(1.0 / series(1.7e8, 4.1e9), 1.0 / 1.7e8 + 1.0 / 4.1e9, 1e-22);
}

TEST(ContactSeries, EqualSpringsGiveHalf)
{
  for (double k : {1.0, 3.3e7, 8.0e10}) EXPECT_DOUBLE_EQ(series(k, k), 0.5 * k);
}

TEST(ContactSeries, SymmetricAndBoundedByTheSofter)
{
  const double a = 2.3e9, b = 7.1e8;
  EXPECT_EQ(series(a, b), series(b, a));
  EXPECT_LT(series(a, b), std::min(a, b));
  EXPECT_GT(series(a, b), 0.5 * std::min(a, b));
}

TEST(ContactSeries, ZeroSpringGivesZeroWithoutNaN)
{
  EXPECT_EQ(series(5e9, 0.0), 0.0);
  EXPECT_EQ(series(0.0, 5e9), 0.0);
  EXPECT_EQ(series(0.0, 0.0), 0.0);    // no 0/0
  EXPECT_FALSE(std::isnan(series(0.0, 0.0)));
}

/* ------------------------------------------------------------------ contact_from_balls */

TEST(ContactFromBalls, EqualBallsKnIsTEc)
{
  const double t = 0.5, ec = 62e9, ratio = 2.5;
  const ContactLaw c = contact_from_balls(t, ec, ratio, 0.5, ec, ratio, 0.5);
  EXPECT_DOUBLE_EQ(c.kn, t * ec);             // two balls of 2 t Ec in series
  EXPECT_DOUBLE_EQ(c.ks, t * ec / ratio);
  EXPECT_DOUBLE_EQ(c.mu, 0.5);
  // unit thickness (the default): Kn = Ec
  const ContactLaw u = contact_from_balls(1.0, ec, ratio, 0.5, ec, ratio, 0.5);
  EXPECT_DOUBLE_EQ(u.kn, ec);
}

TEST(ContactFromBalls, UnequalBallsClosedForm)
{
  const double t = 0.02, e1 = 62e9, r1 = 2.5, mu1 = 0.5, e2 = 20e9, r2 = 1.5, mu2 = 0.3;
  const ContactLaw c = contact_from_balls(t, e1, r1, mu1, e2, r2, mu2);
  // Kn = 2t E1 E2 / (E1 + E2), Ks = 2t E1 E2 / (E1 r2 + E2 r1)
  EXPECT_NEAR(c.kn, 2.0 * t * e1 * e2 / (e1 + e2), 1e-12 * c.kn);
  EXPECT_NEAR(c.ks, 2.0 * t * e1 * e2 / (e1 * r2 + e2 * r1), 1e-12 * c.ks);
  EXPECT_DOUBLE_EQ(c.mu, 0.3);    // min(mu1, mu2)
  // symmetric in the two balls
  const ContactLaw d = contact_from_balls(t, e2, r2, mu2, e1, r1, mu1);
  EXPECT_DOUBLE_EQ(c.kn, d.kn);
  EXPECT_DOUBLE_EQ(c.ks, d.ks);
  EXPECT_EQ(c.mu, d.mu);
}

TEST(ContactFromBalls, LinearInThickness)
{
  const ContactLaw a = contact_from_balls(1.0, 62e9, 2.5, 0.5, 30e9, 2.0, 0.5);
  const ContactLaw b = contact_from_balls(0.25, 62e9, 2.5, 0.5, 30e9, 2.0, 0.5);
  EXPECT_DOUBLE_EQ(b.kn, 0.25 * a.kn);
  EXPECT_DOUBLE_EQ(b.ks, 0.25 * a.ks);
}

TEST(ContactFromBalls, ZeroFrictionOnOneSideGivesZero)
{
  const ContactLaw c = contact_from_balls(1.0, 62e9, 2.5, 0.0, 62e9, 2.5, 0.7);
  EXPECT_EQ(c.mu, 0.0);
}

/* ------------------------------------------------------------------ normal force */

TEST(ContactNormal, CompressionOnly)
{
  ContactLaw c;
  c.kn = 3e9;
  EXPECT_DOUBLE_EQ(contact_normal_force(c, 2e-6), 3e9 * 2e-6);
  EXPECT_GT(contact_normal_force(c, 1e-12), 0.0);
  EXPECT_EQ(contact_normal_force(c, 0.0), 0.0);
  EXPECT_EQ(contact_normal_force(c, -1e-6), 0.0);    // gap: no tension
  EXPECT_EQ(contact_normal_force(c, -1.0), 0.0);
}

/* ------------------------------------------------------------------ shear update */

namespace {
ContactLaw law()
{
  ContactLaw c;
  c.kn = 4e9;
  c.ks = 1e9;
  c.mu = 0.5;
  return c;
}
}    // namespace

TEST(ContactShear, ElasticIncrementsSumBelowLimit)
{
  const ContactLaw c = law();
  const double fn = 1000.0;    // limit mu fn = 500
  const std::vector<double> dus = {1e-8, -3e-8, 5e-8, 2e-8, -1e-8};
  double fs = 0.0, sum = 0.0;
  for (double d : dus) {
    EXPECT_FALSE(contact_shear_update(c, fn, d, fs));
    sum += d;
    EXPECT_NEAR(fs, -c.ks * sum, 1e-9);
  }
  EXPECT_NEAR(fs, -c.ks * 4e-8, 1e-9);    // = -40 N
}

TEST(ContactShear, ClampPositiveAndNegative)
{
  const ContactLaw c = law();
  const double fn = 1000.0, fmax = 500.0;
  double fs = 0.0;
  EXPECT_TRUE(contact_shear_update(c, fn, -1e-6, fs));    // trial +1000 N
  EXPECT_DOUBLE_EQ(fs, fmax);
  fs = 0.0;
  EXPECT_TRUE(contact_shear_update(c, fn, 1e-6, fs));     // trial -1000 N
  EXPECT_DOUBLE_EQ(fs, -fmax);
  // keeps sliding: stays at the limit
  EXPECT_TRUE(contact_shear_update(c, fn, 1e-6, fs));
  EXPECT_DOUBLE_EQ(fs, -fmax);
}

TEST(ContactSlipDissipation, LimitForceTimesPlasticSlip)
{
  const ContactLaw c = law();    // ks 1e9, mu 0.5
  const std::vector<double> fns = {1000.0, 1000.0, 1000.0, 400.0, 900.0};
  const std::vector<double> dus = {1e-8, -8e-7, -1e-7, 2e-6, 3e-7};
  double fs = 0.0, total = 0.0;
  for (size_t k = 0; k < dus.size(); k++) {
    const double ftrial = fs - c.ks * dus[k];
    const bool slip = contact_shear_update(c, fns[k], dus[k], fs);
    const double d = contact_slip_dissipation(c, ftrial, fs);
    if (!slip) {
      EXPECT_EQ(d, 0.0);
      continue;
    }
    EXPECT_GT(d, 0.0);
    // |limit| x plastic slip
    EXPECT_NEAR(d, 0.5 * fns[k] * std::fabs(ftrial - fs) / c.ks, 1e-12);
    EXPECT_LT(d, 0.5 * (ftrial * ftrial - fs * fs) / c.ks);    // below the trial-state excess
    total += d;
  }
  EXPECT_GT(total, 0.0);
  ContactLaw c0 = c;
  c0.ks = 0.0;
  EXPECT_EQ(contact_slip_dissipation(c0, 5.0, 1.0), 0.0);    // no shear spring
}

TEST(ContactShear, ExactlyAtLimitIsNotSlip)
{
  ContactLaw c;
  c.ks = 1.0;
  c.mu = 0.5;
  const double fn = 2.0;    // fmax = 1 (exact)
  double fs = 0.0;
  EXPECT_FALSE(contact_shear_update(c, fn, -1.0, fs));    // |fs| == mu fn: not slipping
  EXPECT_EQ(fs, 1.0);
  fs = 0.0;
  EXPECT_FALSE(contact_shear_update(c, fn, 1.0, fs));
  EXPECT_EQ(fs, -1.0);
  fs = 0.0;
  EXPECT_TRUE(contact_shear_update(c, fn, std::nextafter(1.0, 2.0), fs));
  EXPECT_EQ(fs, -1.0);
}

TEST(ContactShear, UnloadingFromSlipIsElastic)
{
  const ContactLaw c = law();
  const double fn = 1000.0;
  double fs = 0.0;
  EXPECT_TRUE(contact_shear_update(c, fn, -1e-6, fs));    // at +500
  EXPECT_FALSE(contact_shear_update(c, fn, 2e-7, fs));    // back by ks * 2e-7 = 200
  EXPECT_NEAR(fs, 300.0, 1e-9);
}

TEST(ContactShear, LimitFollowsNormalForce)
{
  const ContactLaw c = law();
  double fs = 400.0;
  EXPECT_TRUE(contact_shear_update(c, 600.0, 0.0, fs));    // normal force dropped: limit 300
  EXPECT_DOUBLE_EQ(fs, 300.0);
  fs = -400.0;
  EXPECT_TRUE(contact_shear_update(c, 600.0, 0.0, fs));
  EXPECT_DOUBLE_EQ(fs, -300.0);
  fs = 250.0;
  EXPECT_FALSE(contact_shear_update(c, 600.0, 0.0, fs));
  EXPECT_EQ(fs, 250.0);
}

TEST(ContactShear, NoNormalForceOrNoFrictionMeansNoShear)
{
  ContactLaw c = law();
  double fs = 0.0;
  EXPECT_TRUE(contact_shear_update(c, 0.0, 1e-6, fs));
  EXPECT_EQ(fs, 0.0);
  c.mu = 0.0;
  fs = 0.0;
  EXPECT_TRUE(contact_shear_update(c, 1000.0, -1e-6, fs));
  EXPECT_EQ(fs, 0.0);
  fs = 0.0;
  EXPECT_FALSE(contact_shear_update(c, 1000.0, 0.0, fs));    // nothing moved: no slip
  EXPECT_EQ(fs, 0.0);
}

/* ------------------------------------------------------------------ energy */

TEST(ContactEnergy, ClosedForm)
{
  const ContactLaw c = law();
  const double ov = 3e-7, fs = -120.0;
  EXPECT_NEAR(contact_energy(c, ov, fs), 0.5 * c.kn * ov * ov + 0.5 * fs * fs / c.ks, 1e-15);
  EXPECT_DOUBLE_EQ(contact_energy(c, ov, fs), contact_energy(c, ov, -fs));
  EXPECT_EQ(contact_energy(c, 0.0, 0.0), 0.0);
  // no normal energy with a gap
  EXPECT_DOUBLE_EQ(contact_energy(c, -1e-6, fs), 0.5 * fs * fs / c.ks);
  EXPECT_EQ(contact_energy(c, -1e-6, 0.0), 0.0);
}

TEST(ContactEnergy, NoShearTermWithoutShearStiffness)
{
  ContactLaw c = law();
  c.ks = 0.0;
  const double e = contact_energy(c, 2e-7, 50.0);
  EXPECT_TRUE(std::isfinite(e));
  EXPECT_DOUBLE_EQ(e, 0.5 * c.kn * 4e-14);
}

TEST(ContactEnergy, NormalEnergyIsWorkOfNormalForce)
{
  // integral of Kn x dx from 0 to ov = 1/2 Kn ov^2 = 1/2 Fn ov
  const ContactLaw c = law();
  const double ov = 5e-7;
  EXPECT_DOUBLE_EQ(contact_energy(c, ov, 0.0), 0.5 * contact_normal_force(c, ov) * ov);
}
