/* ROCKDEM: LAMMPS-free kernels for quasi-static dynamics (doc/physics.md section 6):
   local (non-viscous) damping and the critical time step of one body. */

#ifndef ROCKDEM_PHYSICS_DYNAMICS_H
#define ROCKDEM_PHYSICS_DYNAMICS_H

#include <algorithm>
#include <cmath>
#include <limits>

namespace ROCKDEM {

// PFC local damping of one degree of freedom: F_d = -alpha |F| sign(v), sign(0) = 0,
// returns the damped force F + F_d
inline double local_damping(double f, double v, double alpha)
{
  if (v > 0.0) return f - alpha * std::fabs(f);
  if (v < 0.0) return f + alpha * std::fabs(f);
  return f;
}

// energy removed by local damping over one step: minus the work of the damping force
// F_d = local_damping(f, vsign, alpha) - f (signs from the velocity the damping saw) on the
// velocity v the integrator pairs with the force (velocity Verlet: the full-step one, for which
// sum_k F_k v dt is exactly the change of the half-step kinetic energy)
inline double local_damping_dissipation(double f, double vsign, double alpha, double v, double dt)
{
  return -(local_damping(f, vsign, alpha) - f) * v * dt;
}

// critical time step of one body: min(sqrt(m / kt), sqrt(I / kr)); infinite when free
inline double body_critical_dt(double mass, double inertia, double kt, double kr)
{
  double dt = std::numeric_limits<double>::infinity();
  if (kt > 0.0) dt = std::sqrt(mass / kt);
  if (kr > 0.0) dt = std::fmin(dt, std::sqrt(inertia / kr));
  return dt;
}

// Per-disk stiffness sums of the critical step: translational kt, rotational kr about the
// disk centre, and the moments that give the rotational stiffness about any other point
// (a clump's centroid). An interaction of the disk acts at c = x + a n (n: unit normal
// towards the partner) with normal stiffness kn, shear stiffness ks and bending kbend.
enum StiffnessSum { K_T, K_R, K_NXX, K_NYY, K_NXY, K_SXX, K_SYY, K_SXY, K_SAX, K_SAY, K_NUM };

inline void add_interaction_stiffness(double *k, double kn, double ks, double nx, double ny,
                                      double a, double kbend)
{
  k[K_T] += std::max(kn, ks);
  k[K_R] += kbend + ks * a * a;
  k[K_NXX] += kn * nx * nx;
  k[K_NYY] += kn * ny * ny;
  k[K_NXY] += kn * nx * ny;
  k[K_SXX] += ks * nx * nx;
  k[K_SYY] += ks * ny * ny;
  k[K_SXY] += ks * nx * ny;
  k[K_SAX] += ks * a * nx;
  k[K_SAY] += ks * a * ny;
}

// Rotational stiffness of the disk's interactions about a pivot at x - d (d = disk centre
// minus pivot): a rotation theta moves c by theta z x r, r = d + a n, stretching the normal
// spring by theta (r x n) and the shear spring by theta (r . n):
// sum kbend + kn (d x n)^2 + ks (d . n + a)^2. With d = 0 it is kr.
inline double rotational_stiffness_about(const double *k, double dx, double dy)
{
  return k[K_R] + dx * dx * k[K_NYY] - 2.0 * dx * dy * k[K_NXY] + dy * dy * k[K_NXX] +
      dx * dx * k[K_SXX] + 2.0 * dx * dy * k[K_SXY] + dy * dy * k[K_SYY] +
      2.0 * (dx * k[K_SAX] + dy * k[K_SAY]);
}

}    // namespace ROCKDEM

#endif
