/* ROCKDEM: LAMMPS-free kernels of the 2D parallel bond (Potyondy & Cundall 2004, PFC2D 3.x).
   Plain structs in, numbers out: unit-tested with GoogleTest without a LAMMPS instance.
   Sign convention: the normal force Fn is tension positive; the bond acts on disk 2 with
   -Fn n + Fs t and moment M, on disk 1 with the opposite, n from disk 1 to disk 2 and
   t = z x n. */

#ifndef ROCKDEM_PHYSICS_PBOND_H
#define ROCKDEM_PHYSICS_PBOND_H

#include <algorithm>
#include <cmath>

namespace ROCKDEM {

// per-type parameters of a parallel bond
struct PBondParams {
  double emod = 0.0;     // bond modulus Ec_bar
  double kratio = 1.0;   // kn_bar / ks_bar
  double lambda = 1.0;   // radius multiplier lambda_bar
  double thick = 1.0;    // out-of-plane thickness t
  double beta = 1.0;     // moment contribution factor beta_bar
  double tanphi = 0.0;   // tan of the bond friction angle phi_bar (Mohr-Coulomb shear strength)
};

// geometry and stiffness of one bond between disks of radii r1, r2
struct PBondGeom {
  double rbar;      // bond radius lambda min(R1,R2)
  double area;      // A = 2 rbar t
  double inertia;   // I = 2/3 rbar^3 t
  double kn;        // normal stiffness per unit area Ec / (R1 + R2)
  double ks;        // shear stiffness per unit area kn / kratio
};

inline PBondGeom pbond_geometry(const PBondParams &p, double r1, double r2)
{
  PBondGeom g;
  g.rbar = p.lambda * std::min(r1, r2);
  g.area = 2.0 * g.rbar * p.thick;
  g.inertia = (2.0 / 3.0) * g.rbar * g.rbar * g.rbar * p.thick;
  g.kn = p.emod / (r1 + r2);
  g.ks = g.kn / p.kratio;
  return g;
}

// incremental bond state carried between steps (the normal force is the sum of exact
// increments of the centre distance, so it is kept as the distance at creation)
struct PBondState {
  double d0 = 0.0;   // centre distance when the bond was created
  double fs = 0.0;   // shear force on disk 2 along t
  double m = 0.0;    // moment on disk 2
};

inline double pbond_normal_force(const PBondGeom &g, double d0, double d)
{
  return g.kn * g.area * (d - d0);
}

// one step: dus = relative tangential displacement of disk 2 at the contact point along t,
// dtheta = (omega2 - omega1) dt
inline void pbond_increment(PBondState &s, const PBondGeom &g, double dus, double dtheta)
{
  s.fs -= g.ks * g.area * dus;
  s.m -= g.kn * g.inertia * dtheta;
}

// stresses at the bond periphery: tensile sigma = Fn/A + beta |M| rbar / I, shear tau = |Fs|/A
inline double pbond_sigma(const PBondGeom &g, double beta, double fn, double m)
{
  return fn / g.area + beta * std::fabs(m) * g.rbar / g.inertia;
}

inline double pbond_tau(const PBondGeom &g, double fs) { return std::fabs(fs) / g.area; }

enum class Failure : int { none = 0, tension = 1, shear = 2 };

// failure test of doc/physics.md section 3: tension first, then shear against the Mohr-Coulomb
// strength tau_c - sigma_avg tan(phi), sigma_avg = Fn / A (tension positive)
inline Failure pbond_failure(const PBondGeom &g, const PBondParams &p, double sigc, double tauc,
                             double fn, double fs, double m)
{
  if (pbond_sigma(g, p.beta, fn, m) >= sigc) return Failure::tension;
  const double tau_strength = tauc - (fn / g.area) * p.tanphi;
  if (pbond_tau(g, fs) >= tau_strength) return Failure::shear;
  return Failure::none;
}

// elastic energy stored in the bond springs
inline double pbond_energy(const PBondGeom &g, double fn, double fs, double m)
{
  double e = 0.5 * fn * fn / (g.kn * g.area) + 0.5 * m * m / (g.kn * g.inertia);
  if (g.ks > 0.0) e += 0.5 * fs * fs / (g.ks * g.area);
  return e;
}

// crack orientation: the crack is perpendicular to n, angle of n + 90 deg folded to [0,180)
inline double crack_angle_deg(double nx, double ny)
{
  double a = std::atan2(ny, nx) * 180.0 / M_PI + 90.0;
  a = std::fmod(a, 180.0);
  if (a < 0.0) a += 180.0;
  if (a >= 180.0) a -= 180.0;
  return a;
}

}    // namespace ROCKDEM

#endif
