/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: critical time step (model.md section 6).
   For each disk: kt = sum over its contacts and bonds of max(normal, shear) stiffness,
   kr = sum of bond rotational stiffness kn I plus the shear springs' lever-arm terms
   ks a^2; dt_b = min(sqrt(m/kt), sqrt(I/kr)) with the disc inertia I = m R^2 / 2.
   The recommended step is safety x min dt_b; a larger timestep is warned about.
------------------------------------------------------------------------- */

#include "fix_rock_timestep.h"

#include "atom.h"
#include "bond_rock_pbond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_rock_contact.h"
#include "update.h"

#include "physics/dynamics.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group rock/timestep [safety f] [every N]
------------------------------------------------------------------------- */

FixRockTimestep::FixRockTimestep(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), safety(0.8), dt_crit(0.0), warned(0), warned_crit(0), nmax(0), kt(nullptr), kr(nullptr),
    pair(nullptr), bond(nullptr)
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  comm_reverse = 2;
  nevery = 0;

  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("fix rock/timestep {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "safety") == 0) {
      safety = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (safety <= 0.0 || safety > 1.0)
        error->all(FLERR, "Fix rock/timestep: safety must be in (0, 1], got {}", safety);
    } else if (strcmp(arg[iarg], "every") == 0) {
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery < 0)
        error->all(FLERR, "Fix rock/timestep: every must be >= 0 (0 = at setup only), got {}",
                   nevery);
    } else {
      error->all(FLERR, "Fix rock/timestep: unknown keyword '{}' (valid: safety, every)",
                 arg[iarg]);
    }
    iarg += 2;
  }
}

/* ---------------------------------------------------------------------- */

FixRockTimestep::~FixRockTimestep()
{
  memory->destroy(kt);
  memory->destroy(kr);
}

/* ---------------------------------------------------------------------- */

int FixRockTimestep::setmask()
{
  return nevery > 0 ? END_OF_STEP : 0;
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::init()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix rock/timestep requires atom attributes radius and rmass");
  pair = dynamic_cast<PairRockContact *>(force->pair_match("rock/contact", 1));
  bond = dynamic_cast<BondRockPBond *>(force->bond_match("rock/pbond"));
  if (!pair && !bond)
    error->all(FLERR, "Fix rock/timestep needs pair_style rock/contact or bond_style rock/pbond");
  warned = 0;
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::setup(int)
{
  evaluate(true);
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::end_of_step()
{
  evaluate(false);
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::evaluate(bool report)
{
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(kt);
    memory->destroy(kr);
    memory->create(kt, nmax, "rock/timestep:kt");
    memory->create(kr, nmax, "rock/timestep:kr");
  }
  for (int i = 0; i < nall; i++) kt[i] = kr[i] = 0.0;
  if (pair) pair->add_stiffness(kt, kr);
  if (bond) bond->add_stiffness(kt, kr);
  comm->reverse_comm(this);

  const double *rmass = atom->rmass;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  double dtmin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double inertia = 0.5 * rmass[i] * radius[i] * radius[i];
    dtmin = std::fmin(dtmin, ROCKDEM::body_critical_dt(rmass[i], inertia, kt[i], kr[i]));
  }
  MPI_Allreduce(&dtmin, &dt_crit, 1, MPI_DOUBLE, MPI_MIN, world);

  const double dt = update->dt;
  if (comm->me == 0 && report)
    utils::logmesg(lmp,
                   "rock/timestep: critical time step {:.6g} (body estimate), safety {} -> "
                   "recommended {:.6g}; timestep {:.6g} = {:.3f} x critical\n",
                   dt_crit, safety, safety * dt_crit, dt, dt / dt_crit);
  // past the critical step itself the central-difference scheme grows every mode faster than
  // the step: say so plainly (detected at setup, or on the step the critical step fell below
  // the timestep with every N), before the energy has grown
  if (dt > dt_crit && !warned_crit) {
    warned_crit = 1;
    warned = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix rock/timestep: timestep {:.6g} exceeds the critical step {:.6g} "
                     "({:.3f} x critical) at step {}: the run is unstable",
                     dt, dt_crit, dt / dt_crit, update->ntimestep);
  }
  if (dt > safety * dt_crit && !warned) {
    warned = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix rock/timestep: timestep {:.6g} exceeds the safe step {:.6g} "
                     "({} x critical {:.6g}): expect an unstable run",
                     dt, safety * dt_crit, safety, dt_crit);
  }
}

/* ---------------------------------------------------------------------- */

double FixRockTimestep::compute_scalar()
{
  return safety * dt_crit;
}

/* ----------------------------------------------------------------------
   1 = critical step before the safety factor, 2 = timestep / critical step
------------------------------------------------------------------------- */

double FixRockTimestep::compute_vector(int n)
{
  if (n == 0) return dt_crit;
  return dt_crit > 0.0 ? update->dt / dt_crit : 0.0;
}

/* ---------------------------------------------------------------------- */

int FixRockTimestep::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = kt[i];
    buf[m++] = kr[i];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    kt[list[i]] += buf[m++];
    kr[list[i]] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double FixRockTimestep::memory_usage()
{
  return 2.0 * nmax * sizeof(double);
}
