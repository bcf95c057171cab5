/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: the setup commands that work on the whole specimen at once
   (rock/clump, rock/floaters) gather fixed-size per-atom records on rank 0 and send back
   per-atom results sorted by tag.
------------------------------------------------------------------------- */

#ifndef LMP_ROCK_GATHER_H
#define LMP_ROCK_GATHER_H

#include "comm.h"
#include "domain.h"
#include "lammps.h"

#include "physics/clump.h"

#include <algorithm>
#include <mpi.h>
#include <vector>

namespace ROCKDEM_LMP {

// the records of every rank (nfields doubles each) on rank 0, in rank order; returns the
// number of records, the same on every rank
inline int gather_records(LAMMPS_NS::LAMMPS *lmp, const std::vector<double> &mine, int nfields,
                          std::vector<double> &all)
{
  MPI_Comm world = lmp->world;
  const int me = lmp->comm->me, nprocs = lmp->comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs);
  int nsend = (int) mine.size();
  MPI_Gather(&nsend, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int ntotal = 0;
  if (me == 0)
    for (int p = 0; p < nprocs; p++) {
      displs[p] = ntotal;
      ntotal += counts[p];
    }
  all.assign(me == 0 ? std::max(ntotal, 1) : 1, 0.0);
  MPI_Gatherv(mine.data(), nsend, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, world);
  int n = ntotal / nfields;
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  return n;
}

// the index of the record with this tag in a table of n records of `stride` doubles sorted by
// the tag held at offset `at`; -1 when absent
inline int find_tag(const std::vector<double> &table, int n, int stride, int at, double tag)
{
  int lo = 0, hi = n - 1;
  while (lo <= hi) {
    const int mid = (lo + hi) / 2;
    const double tm = table[(size_t) mid * stride + at];
    if (tm == tag) return mid;
    if (tm < tag)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return -1;
}

// the simulation box as the gathering kernels see it (xy plane, periodic flags)
inline ROCKDEM::Box2D box2d(LAMMPS_NS::LAMMPS *lmp)
{
  const LAMMPS_NS::Domain *domain = lmp->domain;
  ROCKDEM::Box2D box;
  box.px = domain->xperiodic != 0;
  box.py = domain->yperiodic != 0;
  box.xlo = domain->boxlo[0];
  box.ylo = domain->boxlo[1];
  box.lx = domain->xprd;
  box.ly = domain->yprd;
  return box;
}

}    // namespace ROCKDEM_LMP

#endif
