/* ROCKDEM: LAMMPS-free kernels of the measurement circles (doc/physics.md section 8).
   Used by compute rock/circle: the lens area of a disk partly inside a circle (porosity),
   the Love-Weber branch-force tensor and its porosity-corrected average stress, principal
   stresses and the angle of sigma1 of a 2x2 symmetric tensor, and the least-squares
   velocity gradient of a set of points. */

#ifndef ROCKDEM_PHYSICS_CIRCLE_H
#define ROCKDEM_PHYSICS_CIRCLE_H

#include <algorithm>
#include <cmath>

namespace ROCKDEM {

constexpr double CIRCLE_PI = 3.14159265358979323846;

// area of the part of a disk (radius rd, centre at distance d from the circle's centre)
// that lies inside a circle of radius rc: 0 when apart, the smaller disk when one holds
// the other, otherwise the lens of two intersecting circles
inline double lens_area(double d, double rc, double rd)
{
  d = std::fabs(d);
  if (rc <= 0.0 || rd <= 0.0 || d >= rc + rd) return 0.0;
  const double rmin = std::min(rc, rd);
  if (d <= std::fabs(rc - rd)) return CIRCLE_PI * rmin * rmin;
  // chord of the two rims: at distance x1 from the circle's centre, x2 = d - x1 from the
  // disk's, half-length h (from the product form, which does not cancel); the lens is the
  // sum of the two circular segments, each r^2 alpha - x h with alpha = atan2(h, x)
  // (acos of a cosine near 1 would lose half the digits for a small disk on a big circle)
  const double k = (-d + rc + rd) * (d + rc - rd) * (d - rc + rd) * (d + rc + rd);
  const double h = 0.5 * std::sqrt(std::max(k, 0.0)) / d;
  const double x1 = (d * d + rc * rc - rd * rd) / (2.0 * d), x2 = d - x1;
  const double a = rc * rc * std::atan2(h, x1) - x1 * h + rd * rd * std::atan2(h, x2) - x2 * h;
  return std::clamp(a, 0.0, CIRCLE_PI * rmin * rmin);
}

// branch-force tensor b_ij += l_i f_j (l = contact point - body centre, f = force on the
// body), stored as b = {xx, xy, yx, yy}
inline void branch_add(double *b, double lx, double ly, double fx, double fy)
{
  b[0] += lx * fx;
  b[1] += lx * fy;
  b[2] += ly * fx;
  b[3] += ly * fy;
}

// porosity-corrected Love-Weber average (PFC 3.x): sigma_ij = ((1 - n) / sum V_p) b_ij is
// tension positive; returned compression positive as {sxx, syy, sxy}, sxy the symmetric
// part (b_xy + b_yx) / 2. An empty circle (volume 0) gives 0.
inline void circle_stress(const double *b, double porosity, double volume, double *s)
{
  if (volume <= 0.0) {
    s[0] = s[1] = s[2] = 0.0;
    return;
  }
  const double w = -(1.0 - porosity) / volume;
  s[0] = w * b[0];
  s[1] = w * b[3];
  s[2] = w * 0.5 * (b[1] + b[2]);
}

struct Principal2D {
  double s1;       // major principal stress (largest, compression positive)
  double s3;       // minor principal stress
  double angle;    // direction of s1, degrees counter-clockwise from +x, in (-90, 90]
};

// principal values and the direction of the larger one of {{sxx, sxy}, {sxy, syy}};
// an isotropic tensor has angle 0
inline Principal2D principal_2d(double sxx, double syy, double sxy)
{
  Principal2D p;
  const double c = 0.5 * (sxx + syy);
  const double h = 0.5 * (sxx - syy);
  const double r = std::hypot(h, sxy);
  p.s1 = c + r;
  p.s3 = c - r;
  if (r == 0.0) {
    p.angle = 0.0;
    return p;
  }
  double a = 0.5 * std::atan2(sxy, h) * 180.0 / CIRCLE_PI;    // in [-90, 90]
  if (a <= -90.0) a += 180.0;
  if (a > 90.0) a -= 180.0;
  p.angle = a;
  return p;
}

// sums for the least-squares fit v = v0 + L (x - x0) over a set of points; points are
// best given relative to a nearby origin (the circle centre) to keep the sums well
// conditioned. A flat array, so that ranks can add theirs with one MPI_Allreduce.
struct GradientSums {
  enum { N, X, Y, VX, VY, XX, XY, YY, VXX, VXY, VYX, VYY, NSUM };
  double s[NSUM] = {};
  void add(double x, double y, double vx, double vy)
  {
    s[N] += 1.0;
    s[X] += x;
    s[Y] += y;
    s[VX] += vx;
    s[VY] += vy;
    s[XX] += x * x;
    s[XY] += x * y;
    s[YY] += y * y;
    s[VXX] += vx * x;
    s[VXY] += vx * y;
    s[VYX] += vy * x;
    s[VYY] += vy * y;
  }
};

// velocity gradient L = {dvx/dx, dvx/dy, dvy/dx, dvy/dy} minimising sum |v - v0 - L x|^2
// over the points in s; false (and L = 0) with fewer than 3 points or points on a line
inline bool velocity_gradient(const double *s, double *L)
{
  L[0] = L[1] = L[2] = L[3] = 0.0;
  using G = GradientSums;
  const double n = s[G::N];
  if (n < 3.0) return false;
  const double mx = s[G::X] / n, my = s[G::Y] / n;
  const double mvx = s[G::VX] / n, mvy = s[G::VY] / n;
  const double cxx = s[G::XX] / n - mx * mx;
  const double cxy = s[G::XY] / n - mx * my;
  const double cyy = s[G::YY] / n - my * my;
  const double det = cxx * cyy - cxy * cxy;
  const double scale = cxx + cyy;
  if (!(scale > 0.0) || det <= 1e-12 * scale * scale) return false;
  // covariances of velocity with position
  const double uxx = s[G::VXX] / n - mvx * mx, uxy = s[G::VXY] / n - mvx * my;
  const double uyx = s[G::VYX] / n - mvy * mx, uyy = s[G::VYY] / n - mvy * my;
  // L = U C^-1 with C^-1 = {{cyy, -cxy}, {-cxy, cxx}} / det
  L[0] = (uxx * cyy - uxy * cxy) / det;
  L[1] = (uxy * cxx - uxx * cxy) / det;
  L[2] = (uyx * cyy - uyy * cxy) / det;
  L[3] = (uyy * cxx - uyx * cxy) / det;
  return true;
}

}    // namespace ROCKDEM

#endif
