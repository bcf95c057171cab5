/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: the rigid clumps' centroids over all ranks, the one routine
   that compute rock/circle and fix rock/timestep use (the member formulas, and the clump
   mass properties that rock/clump writes for fix rigid/small, are in physics/clump.h):
   mass = sum of the member masses (overlaps counted twice, PFC's convention), centroid =
   mass-weighted mean of the unwrapped member centres, velocity = mass-weighted mean.
------------------------------------------------------------------------- */

#ifndef LMP_ROCK_CLUMP_BODIES_H
#define LMP_ROCK_CLUMP_BODIES_H

#include "atom.h"
#include "domain.h"
#include "lammps.h"

#include <algorithm>
#include <limits>
#include <mpi.h>
#include <vector>

namespace ROCKDEM_LMP {

struct ClumpCentroids {
  // per body id 0..maxbody (0 unused; a body without members has mass 0)
  std::vector<double> mass, xc, yc, vx, vy;
  std::vector<double> counted;             // members that carry the count bits
  std::vector<LAMMPS_NS::tagint> first;    // smallest member tag
  size_t size() const { return mass.size(); }
};

// the owned atoms i with (mask[i] & selectbits) and body[i] > 0 are the members of body
// body[i]; every rank gets the same sums
inline ClumpCentroids clump_centroids(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::tagint *body,
                                      LAMMPS_NS::tagint maxbody, int selectbits, int countbits)
{
  using LAMMPS_NS::tagint;
  const LAMMPS_NS::Atom *atom = lmp->atom;
  const size_t n = (size_t) maxbody + 1;
  enum { M, MX, MY, MVX, MVY, COUNT, NSUM };
  std::vector<double> loc(NSUM * n, 0.0), sum(NSUM * n, 0.0);
  std::vector<tagint> lfirst(n, std::numeric_limits<tagint>::max());
  ClumpCentroids c;
  c.first.assign(n, std::numeric_limits<tagint>::max());
  double **x = atom->x, **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & selectbits) || body[i] <= 0) continue;
    const size_t m = (size_t) body[i];
    double xu[3];
    lmp->domain->unmap(x[i], atom->image[i], xu);
    const double mi = atom->rmass[i];
    double *s = &loc[NSUM * m];
    s[M] += mi;
    s[MX] += mi * xu[0];
    s[MY] += mi * xu[1];
    s[MVX] += mi * v[i][0];
    s[MVY] += mi * v[i][1];
    if (atom->mask[i] & countbits) s[COUNT] += 1.0;
    lfirst[m] = std::min(lfirst[m], atom->tag[i]);
  }
  MPI_Allreduce(loc.data(), sum.data(), (int) (NSUM * n), MPI_DOUBLE, MPI_SUM, lmp->world);
  MPI_Allreduce(lfirst.data(), c.first.data(), (int) n, MPI_LMP_TAGINT, MPI_MIN, lmp->world);
  for (auto *q : {&c.mass, &c.xc, &c.yc, &c.vx, &c.vy, &c.counted}) q->assign(n, 0.0);
  for (size_t m = 0; m < n; m++) {
    const double *s = &sum[NSUM * m];
    c.mass[m] = s[M];
    c.counted[m] = s[COUNT];
    if (s[M] <= 0.0) continue;
    c.xc[m] = s[MX] / s[M];
    c.yc[m] = s[MY] / s[M];
    c.vx[m] = s[MVX] / s[M];
    c.vy[m] = s[MVY] / s[M];
  }
  return c;
}

}    // namespace ROCKDEM_LMP

#endif
