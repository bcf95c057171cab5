// GoogleTest of the LAMMPS-free dynamics kernels (physics/dynamics.h), doc/physics.md section 6
#include "physics/dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace ROCKDEM;

/* ------------------------------------------------------------------ local damping */

TEST(LocalDampingDissipation, PositiveWhileTheSignHolds)
{
  // F_d = -alpha |F| sign(v): removes alpha |F| |v| dt whatever the force's sign
  EXPECT_DOUBLE_EQ(local_damping_dissipation(10.0, 1.0, 0.7, 2.0, 1e-3), 0.7 * 10.0 * 2.0e-3);
  EXPECT_DOUBLE_EQ(local_damping_dissipation(-10.0, 1.0, 0.7, 2.0, 1e-3), 0.7 * 10.0 * 2.0e-3);
  EXPECT_DOUBLE_EQ(local_damping_dissipation(10.0, -1.0, 0.7, -2.0, 1e-3), 0.7 * 10.0 * 2.0e-3);
  EXPECT_EQ(local_damping_dissipation(10.0, 0.0, 0.7, 2.0, 1e-3), 0.0);    // sign 0: undamped
  // the velocity reversed within the step: the damping force did positive work
  EXPECT_LT(local_damping_dissipation(10.0, 1.0, 0.7, -0.5, 1e-3), 0.0);
}

TEST(LocalDampingDissipation, ClosesTheKineticEnergyOfAVerletStep)
{
  // one mass under a constant force with damping, velocity Verlet: the half-step kinetic
  // energy changes by (F + F_d) v_n dt exactly, so external work - dissipation = dKE
  const double m = 2.0, dt = 1e-3, alpha = 0.7, fext = 3.0;
  double v = 0.1, work = 0.0, diss = 0.0;
  double vh = v;    // half-step velocity before the first force
  const double ke0 = 0.5 * m * vh * vh;
  for (int k = 0; k < 1000; k++) {
    const double s = vh > 0 ? 1.0 : (vh < 0 ? -1.0 : 0.0);
    const double f = local_damping(fext, s, alpha);
    const double vn = vh + 0.5 * dt * f / m;    // full-step velocity paired with f
    work += fext * vn * dt;
    diss += local_damping_dissipation(fext, s, alpha, vn, dt);
    vh = vn + 0.5 * dt * f / m;
    v = vn;
  }
  EXPECT_GT(v, 0.1);
  EXPECT_NEAR(work - diss, 0.5 * m * vh * vh - ke0, 1e-12);
  EXPECT_NEAR(diss, alpha * work, 1e-12);    // constant force along v: alpha of the work
}

TEST(LocalDamping, PositiveVelocity)
{
  // F + F_d, F_d = -alpha |F| sign(v)
  EXPECT_DOUBLE_EQ(local_damping(10.0, 2.0, 0.7), 10.0 - 7.0);      // force along v: reduced
  EXPECT_DOUBLE_EQ(local_damping(-10.0, 2.0, 0.7), -10.0 - 7.0);    // force against v: enhanced
}

TEST(LocalDamping, NegativeVelocity)
{
  EXPECT_DOUBLE_EQ(local_damping(10.0, -2.0, 0.7), 10.0 + 7.0);     // force against v
  EXPECT_DOUBLE_EQ(local_damping(-10.0, -2.0, 0.7), -10.0 + 7.0);   // force along v
}

TEST(LocalDamping, ZeroVelocityNoDamping)
{
  EXPECT_EQ(local_damping(10.0, 0.0, 0.7), 10.0);
  EXPECT_EQ(local_damping(-10.0, 0.0, 0.7), -10.0);
  EXPECT_EQ(local_damping(10.0, -0.0, 0.7), 10.0);    // sign(-0) = 0 too
  EXPECT_EQ(local_damping(-3.5, -0.0, 0.7), -3.5);
}

TEST(LocalDamping, MagnitudeIndependentOfSpeed)
{
  // non-viscous: the damping force depends on sign(v) only
  EXPECT_DOUBLE_EQ(local_damping(4.0, 1e-12, 0.7), local_damping(4.0, 1e3, 0.7));
  EXPECT_DOUBLE_EQ(local_damping(4.0, -1e-12, 0.7), local_damping(4.0, -1e3, 0.7));
}

TEST(LocalDamping, AlphaLimits)
{
  EXPECT_EQ(local_damping(10.0, 1.0, 0.0), 10.0);     // alpha 0: undamped
  EXPECT_EQ(local_damping(-10.0, -1.0, 0.0), -10.0);
  EXPECT_EQ(local_damping(10.0, 1.0, 1.0), 0.0);      // alpha 1, force along v: cancelled
  EXPECT_EQ(local_damping(0.0, 1.0, 0.7), 0.0);       // no force: no damping force
}

TEST(LocalDamping, DampingForceAlwaysOpposesVelocity)
{
  for (double f : {-5.0, -0.1, 0.0, 0.3, 8.0}) {
    for (double v : {-2.0, -1e-9, 1e-9, 3.0}) {
      const double fd = local_damping(f, v, 0.7) - f;
      EXPECT_LE(fd * v, 0.0) << f << " " << v;
      EXPECT_NEAR(std::fabs(fd), 0.7 * std::fabs(f), 1e-15) << f << " " << v;
    }
  }
}

/* ------------------------------------------------------------------ critical time step */

TEST(CriticalDt, MinOfTranslationAndRotation)
{
  EXPECT_DOUBLE_EQ(body_critical_dt(4.0, 1.0, 1.0, 16.0), 0.25);    // min(2, 0.25)
  EXPECT_DOUBLE_EQ(body_critical_dt(4.0, 1.0, 16.0, 1.0), 0.5);     // min(0.5, 1)
}

TEST(CriticalDt, OnlyOneStiffness)
{
  EXPECT_DOUBLE_EQ(body_critical_dt(9.0, 1.0, 4.0, 0.0), 1.5);     // sqrt(m/kt)
  EXPECT_DOUBLE_EQ(body_critical_dt(9.0, 1.0, 0.0, 4.0), 0.5);     // sqrt(I/kr)
}

TEST(CriticalDt, FreeBodyIsInfinite)
{
  const double dt = body_critical_dt(1.0, 1.0, 0.0, 0.0);
  EXPECT_TRUE(std::isinf(dt));
  EXPECT_GT(dt, 0.0);
  EXPECT_EQ(dt, std::numeric_limits<double>::infinity());
}

TEST(CriticalDt, DiskWithBondAndContact)
{
  // a granite disk: m = rho pi R^2 t, I = m R^2 / 2; kt = Kn + kn A, kr = kn I
  const double rho = 2650.0, R = 1e-3, t = 1.0;
  const double m = rho * M_PI * R * R * t, I = 0.5 * m * R * R;
  const double Kn = 62e9;                                   // contact t Ec
  const double knbar = 62e9 / (2 * R), A = 2 * R * t, Ib = 2.0 / 3.0 * R * R * R * t;
  const double kt = Kn + knbar * A, kr = knbar * Ib;
  const double expect = std::min(std::sqrt(m / kt), std::sqrt(I / kr));
  EXPECT_DOUBLE_EQ(body_critical_dt(m, I, kt, kr), expect);
  // for a disk, I/kr = (m R^2/2) / (kn 2/3 R^3 t) and m/kt = m / (Kn + kn 2 R t): here rotation
  // (0.75 m / (31e12 R)) vs translation (m / (124e9)): 0.75/31e9 > 1/124e9, so translation governs
  EXPECT_DOUBLE_EQ(body_critical_dt(m, I, kt, kr), std::sqrt(m / kt));
}

TEST(CriticalDt, ScalesAsSqrtMassOverStiffness)
{
  const double a = body_critical_dt(2.0, 0.5, 3.0, 7.0);
  EXPECT_DOUBLE_EQ(body_critical_dt(8.0, 2.0, 3.0, 7.0), 2.0 * a);     // 4x mass and inertia
  EXPECT_DOUBLE_EQ(body_critical_dt(2.0, 0.5, 12.0, 28.0), 0.5 * a);   // 4x stiffness
}

// rotational stiffness about an arbitrary pivot from the per-disk sums equals the direct sum
// over the springs: a rigid rotation theta about the pivot moves each contact point by
// theta z x r (r from the pivot), stretching the normal spring by its n part and the shear
// spring by its t = z x n part; plus the bonds' bending stiffness
TEST(Dynamics, RotationalStiffnessAboutAPivot)
{
  const double pi = std::acos(-1.0);
  struct Spring {
    double kn, ks, ang, a, kb;
  };
  const Spring springs[] = {{3.0e9, 1.2e9, 0.3, 1.0e-3, 0.0},
                            {2.0e9, 0.8e9, 2.1, 0.9e-3, 5.0e2},
                            {4.0e9, 4.0e9, -1.4, 1.1e-3, 0.0},
                            {1.0e9, 0.1e9, pi, 0.95e-3, 2.0e2}};
  double k[ROCKDEM::K_NUM] = {0.0};
  for (const auto &s : springs)
    ROCKDEM::add_interaction_stiffness(k, s.kn, s.ks, std::cos(s.ang), std::sin(s.ang), s.a, s.kb);
  double kt = 0.0, kr0 = 0.0;
  for (const auto &s : springs) {
    kt += std::max(s.kn, s.ks);
    kr0 += s.kb + s.ks * s.a * s.a;
  }
  EXPECT_DOUBLE_EQ(k[ROCKDEM::K_T], kt);
  EXPECT_DOUBLE_EQ(k[ROCKDEM::K_R], kr0);
  EXPECT_DOUBLE_EQ(ROCKDEM::rotational_stiffness_about(k, 0.0, 0.0), kr0);
  const double pivots[][2] = {{1.3e-3, 0.0}, {0.0, -2.0e-3}, {0.7e-3, 1.9e-3}, {-2.5e-3, -0.4e-3}};
  for (const auto &d : pivots) {
    double direct = 0.0;
    for (const auto &s : springs) {
      const double nx = std::cos(s.ang), ny = std::sin(s.ang);
      const double rx = d[0] + s.a * nx, ry = d[1] + s.a * ny;
      // z x r = (-ry, rx); normal stretch (z x r).n, shear stretch (z x r).(z x n) = r.n
      const double dn = -ry * nx + rx * ny, ds = rx * nx + ry * ny;
      direct += s.kn * dn * dn + s.ks * ds * ds + s.kb;
    }
    EXPECT_NEAR(ROCKDEM::rotational_stiffness_about(k, d[0], d[1]), direct, 1e-12 * direct);
  }
}

/* ------------------------------------------------------------------ planar rigid-body step */

namespace {
// rotation matrix (body to space) of a unit quaternion (w, x, y, z), row-major
void quat_matrix(const double *q, double m[3][3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  m[0][0] = w * w + x * x - y * y - z * z;
  m[0][1] = 2 * (x * y - w * z);
  m[0][2] = 2 * (x * z + w * y);
  m[1][0] = 2 * (x * y + w * z);
  m[1][1] = w * w - x * x + y * y - z * z;
  m[1][2] = 2 * (y * z - w * x);
  m[2][0] = 2 * (x * z - w * y);
  m[2][1] = 2 * (y * z + w * x);
  m[2][2] = w * w - x * x - y * y + z * z;
}
}    // namespace

TEST(PlanarRigid, QuaternionTurnsTheBodyAboutSpaceZ)
{
  // any orientation (not only one about z): the step is R <- Rz(theta) R
  double q[4] = {0.6, -0.2, 0.5, 0.3};
  const double n = std::sqrt(0.36 + 0.04 + 0.25 + 0.09);
  for (double &c : q) c /= n;
  double before[3][3], after[3][3];
  quat_matrix(q, before);
  const double theta = 0.37;
  planar_rotate_quat(q, theta);
  quat_matrix(q, after);
  const double c = std::cos(theta), s = std::sin(theta);
  for (int j = 0; j < 3; j++) {
    EXPECT_NEAR(after[0][j], c * before[0][j] - s * before[1][j], 1e-15);
    EXPECT_NEAR(after[1][j], s * before[0][j] + c * before[1][j], 1e-15);
    EXPECT_NEAR(after[2][j], before[2][j], 1e-15);
  }
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
}

TEST(PlanarRigid, StepsAddUpToTheAngleTurned)
{
  // a free body spinning at omega: a million steps of omega dt turn it by omega t
  double q[4] = {1.0, 0.0, 0.0, 0.0};
  const double omega = 3.0, dt = 1.0e-6;
  const int n = 1000000;
  for (int i = 0; i < n; i++) planar_rotate_quat(q, omega * dt);
  const double angle = 2.0 * std::atan2(q[3], q[0]);
  EXPECT_NEAR(std::remainder(angle - omega * dt * n, 2 * M_PI), 0.0, 1e-9);
  EXPECT_EQ(q[1], 0.0);
  EXPECT_EQ(q[2], 0.0);
}

TEST(PlanarRigid, InverseIzzOfAPlanarBodyInAnyPrincipalFrame)
{
  // principal moments of a planar body: two in-plane axes and z (Izz = Ixx + Iyy); the axis
  // along z may be any of the three body axes, and the in-plane ones at any angle
  const double ip[2] = {2.0e-9, 5.0e-9}, izz = ip[0] + ip[1], phi = 0.8;
  const double c = std::cos(phi), s = std::sin(phi);
  const double a[3] = {c, s, 0.0}, b[3] = {-s, c, 0.0}, z[3] = {0.0, 0.0, 1.0};
  const double idiag_z_last[3] = {ip[0], ip[1], izz};
  EXPECT_NEAR(planar_inverse_izz(a, b, z, idiag_z_last), 1.0 / izz, 1e-12 / izz);
  const double idiag_z_first[3] = {izz, ip[0], ip[1]};
  EXPECT_NEAR(planar_inverse_izz(z, a, b, idiag_z_first), 1.0 / izz, 1e-12 / izz);
  // a zero moment about an in-plane axis (coplanar points) is skipped, not divided by
  const double idiag_zero[3] = {0.0, ip[1], izz};
  EXPECT_NEAR(planar_inverse_izz(a, b, z, idiag_zero), 1.0 / izz, 1e-12 / izz);
}

TEST(PlanarRigid, HalfTurnSeriesEqualsCosAndSin)
{
  for (double h : {0.0, 1e-12, -3e-9, 2.5e-6, -7e-5, 4e-4, -9.99e-4, 1e-3, 0.3, -2.0}) {
    double c, s;
    planar_half_turn(h, c, s);
    EXPECT_NEAR(c, std::cos(h), 2.3e-16) << h;    // within two units of the last place
    EXPECT_NEAR(s, std::sin(h), 2.3e-16 * std::fabs(h)) << h;
  }
}
