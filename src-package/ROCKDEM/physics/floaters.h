/* ROCKDEM: floater elimination by geometric growth (doc/command_rock_floaters.rst), LAMMPS-free.

   A floater is a disk with fewer than N contacts (overlapping disks, and the sides of a
   rectangular vessel when given). Growing floaters by a fixed factor step after step, while
   the packing moves, pushes their neighbours off their own contacts and drives the stress
   far above the isotropic stress the packing was brought to; growing one in place until it
   reaches its N-th neighbour presses it into the neighbours it touches already by that gap.
   Here each floater instead becomes the largest circle that fits its cage: its centre moves
   (within its own radius) to where the distance to the nearest neighbour surface (disk or
   vessel side) is largest, and its radius is that distance plus a small overlap. There it
   touches three neighbours or more, each by that overlap, and the stress is hardly touched
   (N > 3 is met only where the cage offers it).

   Floaters are visited in tag order and placed one after another, each seeing where the
   earlier ones went, so the result is a function of the tags and coordinates only; a later
   floater can move off an earlier one, so a caller repeats the call while floaters remain.
   A floater whose circle exceeds the growth cap, or whose cage is open (the circle then
   touches fewer than N neighbours), stays as it is and is counted as left. */

#ifndef ROCKDEM_PHYSICS_FLOATERS_H
#define ROCKDEM_PHYSICS_FLOATERS_H

#include "clump.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace ROCKDEM {

struct FloaterParams {
  int contacts = 3;           // a disk with fewer contacts is a floater
  double overlap = 1e-4;      // a grown floater overlaps its N-th neighbour by overlap x R
  double max_growth = 0.2;    // no disk grows by more than max_growth x R
  bool have_box = false;      // vessel sides count as contacts (x = xlo, xhi; y = ylo, yhi)
  double xlo = 0.0, xhi = 0.0, ylo = 0.0, yhi = 0.0;
};

struct FloaterResult {
  int floaters = 0;               // floaters found before growing
  int grown = 0;                  // floaters grown to N contacts
  int left = 0;                   // floaters whose N-th gap exceeds the cap (not grown)
  double max_rel_growth = 0.0;    // largest growth (R_new / R - 1) applied
};

// surface gaps of disk i to every disk within reach and to the vessel sides (negative:
// overlap), sorted ascending
inline void floater_gaps(int i, int n, const double *x, const double *y, const double *r,
                         const DiskGrid &grid, double reach, const FloaterParams &p,
                         const Box2D &box, std::vector<double> &gaps)
{
  gaps.clear();
  grid.for_each_within(x[i], y[i], reach, [&](int k) {
    if (k == i) return;
    double dx = x[k] - x[i], dy = y[k] - y[i];
    box.min_image(dx, dy);
    gaps.push_back(std::sqrt(dx * dx + dy * dy) - r[i] - r[k]);
  });
  if (p.have_box) {
    gaps.push_back(x[i] - p.xlo - r[i]);
    gaps.push_back(p.xhi - x[i] - r[i]);
    gaps.push_back(y[i] - p.ylo - r[i]);
    gaps.push_back(p.yhi - y[i] - r[i]);
  }
  std::sort(gaps.begin(), gaps.end());
}

// the distance from (cx, cy) to the nearest neighbour surface of disk i (disks within reach
// of its centre, and the vessel sides): the radius of the largest circle there
inline double empty_radius(int i, double cx, double cy, const double *x, const double *y,
                           const double *r, const DiskGrid &grid, double reach,
                           const FloaterParams &p, const Box2D &box)
{
  double d = INFINITY;
  grid.for_each_within(x[i], y[i], reach, [&](int k) {
    if (k == i) return;
    double dx = x[k] - cx, dy = y[k] - cy;
    box.min_image(dx, dy);
    d = std::min(d, std::sqrt(dx * dx + dy * dy) - r[k]);
  });
  if (p.have_box) d = std::min({d, cx - p.xlo, p.xhi - cx, cy - p.ylo, p.yhi - cy});
  return d;
}

// the centre, near (x0, y0) and at most `span` from it, of the largest empty circle: Nelder-Mead
// on -empty_radius (a max-min of distances: its local maximum is where three surfaces are
// equally near, the circle tangent to three neighbours)
inline double largest_empty_circle(int i, const double *x, const double *y, const double *r,
                                   const DiskGrid &grid, double reach, const FloaterParams &p,
                                   const Box2D &box, double span, double &cx, double &cy)
{
  const double x0 = x[i], y0 = y[i];
  auto f = [&](double px, double py) -> double {
    if (std::hypot(px - x0, py - y0) > span) return HUGE_VAL;
    return -empty_radius(i, px, py, x, y, r, grid, reach, p, box);
  };
  const double h = 0.05 * r[i];
  double sx[3] = {x0, x0 + h, x0}, sy[3] = {y0, y0, y0 + h}, sf[3];
  for (int k = 0; k < 3; k++) sf[k] = f(sx[k], sy[k]);
  for (int it = 0; it < 400; it++) {
    // order: best (lowest) first
    for (int a = 0; a < 2; a++)
      for (int b = 0; b < 2 - a; b++)
        if (sf[b + 1] < sf[b]) {
          std::swap(sf[b], sf[b + 1]);
          std::swap(sx[b], sx[b + 1]);
          std::swap(sy[b], sy[b + 1]);
        }
    const double size = std::max(std::hypot(sx[1] - sx[0], sy[1] - sy[0]),
                                 std::hypot(sx[2] - sx[0], sy[2] - sy[0]));
    if (size < 1e-10 * r[i]) break;
    const double mx = 0.5 * (sx[0] + sx[1]), my = 0.5 * (sy[0] + sy[1]);
    const double rx = 2.0 * mx - sx[2], ry = 2.0 * my - sy[2], fr = f(rx, ry);
    if (fr < sf[0]) {
      const double ex = 3.0 * mx - 2.0 * sx[2], ey = 3.0 * my - 2.0 * sy[2], fe = f(ex, ey);
      if (fe < fr) {
        sx[2] = ex, sy[2] = ey, sf[2] = fe;
      } else {
        sx[2] = rx, sy[2] = ry, sf[2] = fr;
      }
    } else if (fr < sf[1]) {
      sx[2] = rx, sy[2] = ry, sf[2] = fr;
    } else {
      const double kx = 0.5 * (mx + sx[2]), ky = 0.5 * (my + sy[2]), fk = f(kx, ky);
      if (fk < sf[2]) {
        sx[2] = kx, sy[2] = ky, sf[2] = fk;
      } else {
        for (int k = 1; k < 3; k++) {
          sx[k] = 0.5 * (sx[0] + sx[k]);
          sy[k] = 0.5 * (sy[0] + sy[k]);
          sf[k] = f(sx[k], sy[k]);
        }
      }
    }
  }
  int best = 0;
  for (int k = 1; k < 3; k++)
    if (sf[k] < sf[best]) best = k;
  cx = sx[best];
  cy = sy[best];
  return -sf[best];
}

// turn the floaters among the disks with grow[k] != 0 (the disks are given in tag order)
// into the largest circles that fit their cages; x, y and r are updated in place
inline FloaterResult grow_floaters(int n, double *x, double *y, double *r,
                                   const std::vector<char> &grow, const FloaterParams &p,
                                   const Box2D &box)
{
  FloaterResult res;
  if (n == 0 || p.contacts < 1) return res;
  double rmax = 0.0;
  for (int k = 0; k < n; k++) rmax = std::max(rmax, r[k]);
  // the farthest neighbour surface that matters: a centre moved by up to R, a grown radius,
  // and the largest neighbour
  const double reach = (3.0 + p.max_growth + p.overlap) * rmax;
  std::vector<double> gaps;
  // binned anew after each move: a moved centre may have left its cell
  auto grid = std::make_unique<DiskGrid>(n, x, y, reach, box);
  for (int i = 0; i < n; i++) {
    if (!grow[i]) continue;
    floater_gaps(i, n, x, y, r, *grid, reach, p, box, gaps);
    int ncontacts = 0;
    for (double g : gaps) ncontacts += (g <= 0.0);
    if (ncontacts >= p.contacts) continue;
    res.floaters++;
    double cx = x[i], cy = y[i];
    const double rho = largest_empty_circle(i, x, y, r, *grid, reach, p, box, r[i], cx, cy);
    const double rn = std::max(r[i], rho + p.overlap * r[i]);
    if (!(rn - r[i] <= p.max_growth * r[i]) || !std::isfinite(rho)) {
      res.left++;
      continue;
    }
    // an open cage (the search stopped at its span) gives fewer than N contacts: left as is
    const double ox = x[i], oy = y[i], orad = r[i];
    x[i] = cx;
    y[i] = cy;
    r[i] = rn;
    floater_gaps(i, n, x, y, r, *grid, reach, p, box, gaps);
    int after = 0;
    for (double g : gaps) after += (g <= 0.0);
    if (after < p.contacts) {
      x[i] = ox;
      y[i] = oy;
      r[i] = orad;
      res.left++;
      continue;
    }
    res.max_rel_growth = std::max(res.max_rel_growth, rn / orad - 1.0);
    res.grown++;
    grid = std::make_unique<DiskGrid>(n, x, y, reach, box);
  }
  return res;
}

// the number of floaters among the disks with grow[k] != 0
inline int count_floaters(int n, const double *x, const double *y, const double *r,
                          const std::vector<char> &grow, const FloaterParams &p, const Box2D &box)
{
  double rmax = 0.0;
  for (int k = 0; k < n; k++) rmax = std::max(rmax, r[k]);
  const double reach = 2.0 * rmax;
  DiskGrid grid(n, x, y, reach, box);
  std::vector<double> gaps;
  int nf = 0;
  for (int i = 0; i < n; i++) {
    if (!grow[i]) continue;
    floater_gaps(i, n, x, y, r, grid, reach, p, box, gaps);
    int nc = 0;
    for (double g : gaps) nc += (g <= 0.0);
    nf += (nc < p.contacts);
  }
  return nf;
}

}    // namespace ROCKDEM

#endif
