/* ROCKDEM: LAMMPS-free kernel of the PFC linear contact (doc/physics.md section 2).
   Shared by disk-disk contacts (pair rock/contact) and disk-wall contacts. */

#ifndef ROCKDEM_PHYSICS_CONTACT_H
#define ROCKDEM_PHYSICS_CONTACT_H

#include <algorithm>
#include <cmath>

namespace ROCKDEM {

// largest modulus, stiffness ratio or strength the styles accept: far above any rock in any
// units, and far enough below the double range that forces, energies and the critical step
// stay finite (1e308 overflows to inf and the run goes on to NaN)
constexpr double ARG_MAX = 1e100;

// two springs in series (PFC's rule for ball-ball and ball-wall stiffness)
inline double series(double k1, double k2)
{
  const double s = k1 + k2;
  return s > 0.0 ? k1 * k2 / s : 0.0;
}

struct ContactLaw {
  double kn = 0.0;   // contact normal stiffness (force / length)
  double ks = 0.0;   // contact shear stiffness
  double mu = 0.0;   // friction coefficient
};

// a ball's properties (pair_coeff I I): modulus Ec, stiffness ratio kn/ks, friction
struct Ball {
  double emod = 0.0;
  double ratio = 0.0;
  double mu = 0.0;
};

// a ball's own springs at thickness t: kn_ball = 2 t Ec, ks_ball = kn_ball / ratio
inline ContactLaw ball_springs(double t, const Ball &b)
{
  ContactLaw c;
  c.kn = 2.0 * t * b.emod;
  c.ks = c.kn / b.ratio;
  c.mu = b.mu;
  return c;
}

// contact between balls 1 and 2 of thickness t: ball springs in series, mu = min(mu1, mu2)
inline ContactLaw contact_from_balls(double t, const Ball &b1, const Ball &b2)
{
  const ContactLaw s1 = ball_springs(t, b1), s2 = ball_springs(t, b2);
  ContactLaw c;
  c.kn = series(s1.kn, s2.kn);
  c.ks = series(s1.ks, s2.ks);
  c.mu = std::min(s1.mu, s2.mu);
  return c;
}

// the same from the balls' moduli ec1, ec2, stiffness ratios r1, r2 and frictions
inline ContactLaw contact_from_balls(double t, double ec1, double ratio1, double mu1, double ec2,
                                     double ratio2, double mu2)
{
  return contact_from_balls(t, Ball{ec1, ratio1, mu1}, Ball{ec2, ratio2, mu2});
}

// normal force, compression only
inline double contact_normal_force(const ContactLaw &c, double overlap)
{
  return overlap > 0.0 ? c.kn * overlap : 0.0;
}

// incremental shear force: fs <- fs - ks dus, limited by |fs| <= mu fn (Coulomb slip).
// Returns true when the contact slipped this step.
inline bool contact_shear_update(const ContactLaw &c, double fn, double dus, double &fs)
{
  fs -= c.ks * dus;
  const double fmax = c.mu * fn;
  if (std::fabs(fs) > fmax) {
    fs = std::copysign(fmax, fs);
    return true;
  }
  return false;
}

// energy dissipated by the Coulomb slip of one shear update (fs_trial = fs_old - ks dus, the
// elastic trial force; fs_new = after the slip limit): the limit force times the plastic slip
// (fs_trial - fs_new) / ks, >= 0, 0 without slip. On the step's path (elastic to the limit,
// then sliding at it) dissipation + the spring's energy change = the work of the shear force
// on the increment; the trial-state excess (fs_trial^2 - fs_new^2) / (2 ks) would count the
// overshoot (fs_trial - fs_new)^2 / (2 ks) as well, which grows with violent sliding
// (doc/physics.md section 2; the energy balance of bench/stability.py).
inline double contact_slip_dissipation(const ContactLaw &c, double fs_trial, double fs_new)
{
  if (c.ks <= 0.0) return 0.0;
  return fs_new * (fs_trial - fs_new) / c.ks;
}

inline double contact_energy(const ContactLaw &c, double overlap, double fs)
{
  double e = overlap > 0.0 ? 0.5 * c.kn * overlap * overlap : 0.0;
  if (c.ks > 0.0) e += 0.5 * fs * fs / c.ks;
  return e;
}

}    // namespace ROCKDEM

#endif
