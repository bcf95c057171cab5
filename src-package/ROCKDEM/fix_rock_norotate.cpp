/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: fix rock/norotate (doc/physics.md section 5, the reference's
   "rotation suppressed" case). Zeroes the angular velocity and the torque of the group's
   disks at setup, after the forces of every step (post_force) and at the end of every step,
   so a disk never turns whatever fix or integrator comes after it: the bond rotation
   increment (omega2 - omega1) dt is then zero and the disks only translate.
------------------------------------------------------------------------- */

#include "fix_rock_norotate.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "group.h"
#include "modify.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group rock/norotate
------------------------------------------------------------------------- */

FixRockNoRotate::FixRockNoRotate(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg > 3) error->all(FLERR, "Fix rock/norotate takes no arguments, got '{}'", arg[3]);
  if (!atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix rock/norotate requires atom attributes omega and torque");
  nevery = 1;
}

/* ---------------------------------------------------------------------- */

int FixRockNoRotate::setmask()
{
  return POST_FORCE | MIN_POST_FORCE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixRockNoRotate::init()
{
  // a rigid body turns its members from its own angular momentum: warn about overlaps
  const int *mask = atom->mask;
  for (const auto &f : modify->get_fix_list()) {
    if (!f->rigid_flag) continue;
    int n = 0, nall = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & f->groupbit)) n++;
    MPI_Allreduce(&n, &nall, 1, MPI_INT, MPI_SUM, world);
    if (nall && comm->me == 0)
      error->warning(FLERR,
                     "Fix rock/norotate: {} atoms of group {} are in rigid fix {}: the rotation "
                     "of rigid bodies is not suppressed by this fix",
                     nall, group->names[igroup], f->id);
  }
}

/* ---------------------------------------------------------------------- */

void FixRockNoRotate::zero()
{
  double **omega = atom->omega, **torque = atom->torque;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      omega[i][0] = omega[i][1] = omega[i][2] = 0.0;
      torque[i][0] = torque[i][1] = torque[i][2] = 0.0;
    }
}

void FixRockNoRotate::setup(int)
{
  zero();
}

void FixRockNoRotate::min_setup(int)
{
  zero();
}

void FixRockNoRotate::post_force(int)
{
  zero();
}

void FixRockNoRotate::min_post_force(int)
{
  zero();
}

void FixRockNoRotate::end_of_step()
{
  zero();
}
