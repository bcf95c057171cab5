/* ROCKDEM: LAMMPS-free kernels of 2D polyline walls (doc/physics.md section 7): which parts of a
   polyline a disk touches, and the PFC servo law. */

#ifndef ROCKDEM_PHYSICS_WALL_H
#define ROCKDEM_PHYSICS_WALL_H

#include <algorithm>
#include <cmath>

namespace ROCKDEM {

// A polyline of nvert vertices (x[k], y[k]) has nvert-1 segments. Its features are numbered
// 2k for vertex k and 2s+1 for the interior of segment s, so two features are neighbours
// when their numbers differ by one.
struct WallTouch {
  int feature;       // 2k vertex k, 2s+1 interior of segment s
  double nx, ny;     // unit normal from the wall to the disk centre
  double dist;       // distance from the wall point to the disk centre
};

// neighbours: a vertex and a segment that meets there, or the interiors of two segments
// that share a vertex (a contact can pass straight from one to the next at a joint)
inline bool features_adjacent(int a, int b)
{
  const int d = a > b ? a - b : b - a;
  return d <= 1 || (d == 2 && (a & 1) && (b & 1));
}

// Bounding box of a polyline's vertices. A disk whose centre lies farther than its radius
// outside the box touches no segment (a touch needs distance < r), so the exact test can be
// skipped for it.
struct WallBox {
  double xlo, xhi, ylo, yhi;
  bool apart(double x, double y, double r) const
  {
    return x - r > xhi || x + r < xlo || y - r > yhi || y + r < ylo;
  }
};

inline WallBox wall_box(const double *xv, const double *yv, int n)
{
  WallBox b{xv[0], xv[0], yv[0], yv[0]};
  for (int k = 1; k < n; k++) {
    b.xlo = xv[k] < b.xlo ? xv[k] : b.xlo;
    b.xhi = xv[k] > b.xhi ? xv[k] : b.xhi;
    b.ylo = yv[k] < b.ylo ? yv[k] : b.ylo;
    b.yhi = yv[k] > b.yhi ? yv[k] : b.yhi;
  }
  return b;
}

// All contacts of a disk (centre px, py, radius r) with the polyline, at most maxout.
// Each segment is touched at its closest point to the centre: in its interior, or at an end
// vertex. Rules at a vertex shared by segments A and B:
// - both touched at the vertex (the centre is outside the corner): one contact;
// - A touched in its interior, B at the vertex: where the polyline turns away from the disk
//   (a convex joint, or a straight one) A's contact already covers the wall there, so B's
//   is dropped; where it turns towards the disk (concave) both are real;
// - two contacts whose normals are within 30 degrees are one contact with the wall (a
//   shallow concave joint): the deeper one is kept. A real corner keeps one per side.
inline int polyline_touches(const double *x, const double *y, int nvert, double px, double py,
                            double r, WallTouch *out, int maxout)
{
  const int nseg = nvert - 1;
  constexpr int MAXT = 16;
  WallTouch tmp[MAXT];
  int seg[MAXT];
  int n = 0;
  for (int s = 0; s < nseg && n < MAXT; s++) {
    const double ex = x[s + 1] - x[s], ey = y[s + 1] - y[s];
    const double len2 = ex * ex + ey * ey;
    const double t = ((px - x[s]) * ex + (py - y[s]) * ey) / len2;
    int feature;
    double qx, qy;
    if (t <= 0.0) {
      feature = 2 * s, qx = x[s], qy = y[s];
    } else if (t >= 1.0) {
      feature = 2 * (s + 1), qx = x[s + 1], qy = y[s + 1];
    } else {
      feature = 2 * s + 1, qx = x[s] + t * ex, qy = y[s] + t * ey;
    }
    const double dx = px - qx, dy = py - qy;
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d >= r || d == 0.0) continue;
    tmp[n] = WallTouch{feature, dx / d, dy / d, d};
    seg[n++] = s;
  }
  bool keep[MAXT];
  for (int a = 0; a < n; a++) keep[a] = true;
  for (int a = 0; a < n; a++) {
    if (!keep[a] || (tmp[a].feature & 1)) continue;
    const int k = tmp[a].feature / 2;                          // the vertex
    const int other = (seg[a] == k) ? k - 1 : k;                // the other segment at k
    for (int b = 0; b < n; b++) {
      if (b == a || !keep[b] || seg[b] != other) continue;
      if (tmp[b].feature == tmp[a].feature) {    // both at the vertex: one contact
        keep[a] = false;
        break;
      }
      // b is the interior of the other segment: is the joint convex for this disk?
      const int s0 = k - 1, s1 = k;    // segment s0 ends at k, s1 starts there
      const double e0x = x[k] - x[s0], e0y = y[k] - y[s0];
      const double e1x = x[s1 + 1] - x[k], e1y = y[s1 + 1] - y[k];
      const double turn = e0x * e1y - e0y * e1x;
      const double ox = x[seg[b]], oy = y[seg[b]];
      const double ebx = x[seg[b] + 1] - ox, eby = y[seg[b] + 1] - oy;
      const double side = ebx * (py - oy) - eby * (px - ox);
      if (turn * side <= 0.0) keep[a] = false;
    }
  }
  // shallow joints: contacts with nearly parallel normals are one
  for (int a = 0; a < n; a++) {
    if (!keep[a]) continue;
    for (int b = a + 1; b < n; b++) {
      if (!keep[b]) continue;
      if (tmp[a].nx * tmp[b].nx + tmp[a].ny * tmp[b].ny < 0.8660254037844387) continue;
      if (tmp[a].dist <= tmp[b].dist) {
        keep[b] = false;
      } else {
        keep[a] = false;
        break;
      }
    }
  }
  int m = 0;
  for (int a = 0; a < n && m < maxout; a++)
    if (keep[a]) out[m++] = tmp[a];
  return m;
}

// PFC servo: wall speed along its inward direction, u = G (sigma_target - sigma_measured)
// (compression positive), G = alpha A / (kn_mean Nc dt), |u| <= vmax. With no contact the
// gain uses one contact of stiffness kn_empty.
inline double servo_speed(double sigma_target, double sigma_measured, double alpha, double area,
                          double kn_sum, int ncontact, double kn_empty, double dt, double vmax)
{
  const double kn_total = ncontact > 0 ? kn_sum : kn_empty;
  const double gain = alpha * area / (kn_total * dt);
  const double u = gain * (sigma_target - sigma_measured);
  return std::max(-vmax, std::min(vmax, u));
}

}    // namespace ROCKDEM

#endif
