/* ROCKDEM: LAMMPS-free kernels for quasi-static dynamics (doc/physics.md section 6):
   local (non-viscous) damping, the critical time step of one body, the planar rigid-body step. */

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

// Planar rigid body (a clump of coplanar disks turning about z only). Its z axis is a principal
// axis, so with L = (0, 0, Lz) the angular velocity is (0, 0, Lz / Izz) with
// 1 / Izz = sum_k e_k,z^2 / I_k over the principal axes e_k (space frame) and moments I_k; a zero
// moment (a disk's point-like axis) contributes nothing, as in LAMMPS's angmom_to_omega.
inline double planar_inverse_izz(const double *ex, const double *ey, const double *ez,
                                 const double *idiag)
{
  double s = 0.0;
  if (idiag[0] != 0.0) s += ex[2] * ex[2] / idiag[0];
  if (idiag[1] != 0.0) s += ey[2] * ey[2] / idiag[1];
  if (idiag[2] != 0.0) s += ez[2] * ez[2] / idiag[2];
  return s;
}

// cos and sin of a half-turn h
inline void planar_half_turn(double h, double &c, double &s)
{
  // a clump turns 1e-8..1e-4 rad a step: below 1e-3 the series' next terms (h^6/720, h^7/5040)
  // lie under the rounding of 1, so they equal cos and sin, without the libm call
  if (std::fabs(h) < 1e-3) {
    const double h2 = h * h;
    c = 1.0 - h2 * (0.5 - h2 / 24.0);
    s = h * (1.0 - h2 * (1.0 / 6.0 - h2 / 120.0));
  } else {
    c = std::cos(h);
    s = std::sin(h);
  }
}

// Turn the orientation quaternion q = (w, x, y, z) (body to space) by theta about the space z
// axis: q <- (cos theta/2, 0, 0, sin theta/2) q, renormalised. With no torque during the drift
// and Izz constant, this is the exact free rotation over the step (no iteration needed).
inline void planar_rotate_quat(double *q, double theta)
{
  double c, s;
  planar_half_turn(0.5 * theta, c, s);
  const double w = c * q[0] - s * q[3];
  const double x = c * q[1] - s * q[2];
  const double y = c * q[2] + s * q[1];
  const double z = c * q[3] + s * q[0];
  const double n = 1.0 / std::sqrt(w * w + x * x + y * y + z * z);
  q[0] = w * n;
  q[1] = x * n;
  q[2] = y * n;
  q[3] = z * n;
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
