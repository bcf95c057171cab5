/* ROCKDEM: LAMMPS-free kernels for quasi-static dynamics (model.md section 6):
   local (non-viscous) damping and the critical time step of one body. */

#ifndef ROCKDEM_PHYSICS_DYNAMICS_H
#define ROCKDEM_PHYSICS_DYNAMICS_H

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

}    // namespace ROCKDEM

#endif
