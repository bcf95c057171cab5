/* ROCKDEM: LAMMPS-free kernel of the geometry of one interaction: a disk-disk contact, a
   parallel bond, a disk-wall contact (doc/physics.md sections 2 and 3). The pair, bond and wall
   styles compute it once per interaction and use it for the force law, for the force report
   (compute rock/circle) and for the stiffness estimate (fix rock/timestep), so the three cannot
   drift apart. */

#ifndef ROCKDEM_PHYSICS_INTERACTION_H
#define ROCKDEM_PHYSICS_INTERACTION_H

#include <cmath>

namespace ROCKDEM {

// disks i and j, centre j - centre i = (dx, dy) at distance r
struct DiskPair {
  double r = 0.0;               // centre distance
  double nx = 0.0, ny = 0.0;    // unit normal from i to j
  double tx = 0.0, ty = 0.0;    // unit tangent (-ny, nx): positive shear on j
  double ai = 0.0, aj = 0.0;    // lever arms: centre of i (j) to the contact point along +n (-n)
  // contact point from the centre of i at (xi, yi)
  double cx(double xi) const { return xi + ai * nx; }
  double cy(double yi) const { return yi + ai * ny; }
};

// the disks overlap (strictly): the one test for "in contact"
inline bool disks_touch(double rsq, double ri, double rj)
{
  const double radsum = ri + rj;
  return rsq < radsum * radsum;
}

// PFC's contact point lies on the line of centres, in the middle of the overlap
// d = Ri + Rj - r (of the gap, d < 0, for a stretched bond): ai = Ri - d/2, aj = Rj - d/2.
// Contacts and bonds evaluate it in two roundings that agree to a unit or two in the last place
// (a contact from the overlap, with n = d * (1/r); a bond from the gap, with n = d / r). Each
// style uses its own in its force law, its force report and its stiffness, so those three agree
// exactly, and the styles' results stay reproducible bit for bit (the examples' reference logs).
inline DiskPair contact_geometry(double dx, double dy, double r, double ri, double rj)
{
  DiskPair g;
  g.r = r;
  const double rinv = 1.0 / r;
  g.nx = dx * rinv;
  g.ny = dy * rinv;
  g.tx = -g.ny;
  g.ty = g.nx;
  const double overlap = ri + rj - r;
  g.ai = ri - 0.5 * overlap;
  g.aj = rj - 0.5 * overlap;
  return g;
}

inline DiskPair bond_geometry(double dx, double dy, double r, double ri, double rj)
{
  DiskPair g;
  g.r = r;
  g.nx = dx / r;
  g.ny = dy / r;
  g.tx = -g.ny;
  g.ty = g.nx;
  g.ai = ri + 0.5 * (r - ri - rj);
  g.aj = r - g.ai;
  return g;
}

// a disk of radius R whose centre lies dist from a wall: overlap R - dist, and the contact point
// in the middle of the overlap, a = R - overlap / 2 from the centre towards the wall
struct WallPoint {
  double overlap = 0.0;
  double a = 0.0;
};
inline WallPoint wall_point(double radius, double dist)
{
  WallPoint w;
  w.overlap = radius - dist;
  w.a = radius - 0.5 * w.overlap;
  return w;
}

// shear velocity of j relative to i at the contact point, along t (disk spins wi, wj about z)
inline double shear_velocity(const DiskPair &g, double vix, double viy, double wi, double vjx,
                             double vjy, double wj)
{
  return (vjx - vix) * g.tx + (vjy - viy) * g.ty - wi * g.ai - wj * g.aj;
}

}    // namespace ROCKDEM

#endif
